#!/usr/bin/env bash
# Builds the release preset (installing what it needs, as bootstrap does) and packs it with CPack:
# writes build/release/zermelo-navigator_<version>_<arch>.deb and prints its path as the last line.
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/bootstrap.sh release
# dpkg-dev: dpkg-shlibdeps, which finds the runtime packages; file: CPack tells executables by it.
./scripts/install-packages.sh dpkg-dev file

build=build/release
rm -f "$build"/zermelo-navigator_*.deb
(cd "$build" && cpack -G DEB --config CPackConfig.cmake >&2)
debs=("$build"/zermelo-navigator_*.deb)
if [[ ${#debs[@]} -ne 1 || ! -f ${debs[0]} ]]; then
  echo "package: expected one zermelo-navigator_*.deb in $build, found: ${debs[*]}" >&2
  exit 1
fi
echo "$(cd "$(dirname "${debs[0]}")" && pwd)/$(basename "${debs[0]}")"
