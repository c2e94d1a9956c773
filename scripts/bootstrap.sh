#!/usr/bin/env bash
# Installs the Debian packages Zermelo Navigator needs (as root, or through sudo), then configures
# and builds the release preset (or the preset named first; further arguments go to the configure
# step, e.g. -DZERMELO_WERROR=ON). Quick when nothing changed: apt is skipped when all are present.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config
  qt6-base-dev qt6-base-dev-tools qt6-svg-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools qt6-translations-l10n libgl-dev
  libqcustomplot-dev libeigen3-dev libboost-dev libmuparser-dev catch2 libbenchmark-dev
  # wind files: NetCDF and GRIB (ecCodes, with its sample messages the tests build GRIB files from)
  libnetcdf-dev libeccodes-dev
  fonts-dejavu-core xvfb xauth
  # the build makes the icon's PNGs and the man page; the install test validates the installed files
  librsvg2-bin help2man desktop-file-utils appstream shared-mime-info man-db
)
./scripts/install-packages.sh "${packages[@]}"

preset=${1:-release}
cmake --preset "$preset" "${@:2}" >/dev/null
cmake --build --preset "$preset"
