#!/usr/bin/env bash
# Checks the .deb of scripts/package.sh: its control fields, its file list (printed), the
# validators on the files it installs, and lintian (errors and warnings fail; the rest is shown).
#
# check_deb.sh PACKAGE.deb
set -uo pipefail
deb=$1
failures=0
fail() { echo "FAILED: $*"; failures=$((failures + 1)); }
ok() { echo "ok: $*"; }
for tool in dpkg-deb desktop-file-validate appstreamcli lintian; do
  command -v "$tool" >/dev/null || { echo "FAILED: $tool is not installed"; exit 1; }
done

# The control fields.
field() { dpkg-deb -f "$deb" "$1"; }
version=$(field Version) arch=$(field Architecture)
[[ $(basename "$deb") == "zermelo-navigator_${version}_${arch}.deb" ]] && ok "$(basename "$deb")" \
  || fail "the file name $(basename "$deb") is not zermelo-navigator_${version}_${arch}.deb"
[[ $(field Package) == zermelo-navigator && $(field Section) == science && $arch == "$(dpkg --print-architecture)" ]] \
  || fail "Package/Section/Architecture: $(field Package)/$(field Section)/$arch"
[[ -n $(field Maintainer) && -n $(field Homepage) && -n $(field Description) ]] || fail "Maintainer, Homepage or Description is empty"
depends=$(field Depends)
echo "Depends: $depends"
for p in libqt6core6 libqt6gui6 libqt6widgets6 libqt6svg6 libqcustomplot2.1-qt6 libmuparser2v5 libnetcdf19 libeccodes0; do
  [[ ", $depends," == *", $p "* ]] || fail "Depends lacks $p (dpkg-shlibdeps)"
done

# The files, all under /usr, with what the menu, the icon theme, man and the MIME database need.
dpkg-deb -c "$deb" | awk '{ print $6 }' >"${TMPDIR:-/tmp}/deb-files.$$"
files=${TMPDIR:-/tmp}/deb-files.$$
cat "$files"
grep -v '^\./usr/' "$files" | grep -vx '\./' && fail "files outside /usr"
id=$(grep -o 'applications/[^/]*\.desktop$' "$files" | sed 's|applications/||; s|\.desktop$||')
[[ -n $id ]] || fail "no .desktop entry in share/applications"
expected=(
  usr/bin/zermelo-navigator
  "usr/share/applications/$id.desktop"
  "usr/share/metainfo/$id.metainfo.xml"
  "usr/share/mime/packages/$id.xml"
  "usr/share/icons/hicolor/scalable/apps/$id.svg"
  usr/share/man/man1/zermelo-navigator.1.gz
  usr/share/doc/zermelo-navigator/copyright
  usr/share/doc/zermelo-navigator/changelog.gz
  usr/share/zermelo-navigator/examples/starts.csv
  usr/share/zermelo-navigator/examples/river-crossing.zermelo.json
  usr/share/zermelo-navigator/scenarios/seed-h1-x-axis.zermelo.json
)
for size in 16 22 24 32 48 64 128 256 512; do expected+=("usr/share/icons/hicolor/${size}x${size}/apps/$id.png"); done
for f in "${expected[@]}"; do grep -qx "\./$f" "$files" || fail "the package lacks /$f"; done
n=$(grep -c '^\./usr/share/zermelo-navigator/scenarios/.*\.zermelo\.json$' "$files")
ok "$(grep -vc '/$' "$files") files, $n scenarios"
rm -f "$files"

# The validators, on the files as the package installs them.
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
dpkg-deb -x "$deb" "$root"
out=$(desktop-file-validate "$root/usr/share/applications/$id.desktop" 2>&1)
[[ $? -eq 0 ]] && ! grep -qE ': (error|warning): ' <<<"$out" && ok "desktop-file-validate${out:+: $out}" \
  || fail "desktop-file-validate: $out"
out=$(appstreamcli validate --no-net --no-color "$root/usr/share/metainfo/$id.metainfo.xml" 2>&1)
[[ $? -eq 0 ]] && ok "appstreamcli validate --no-net: $(tail -n1 <<<"$out")" || fail "appstreamcli validate: $out"

# lintian: errors and warnings fail.
tags=$(lintian --display-info --pedantic "$deb" 2>&1 | grep -v 'running with root privileges')
echo "lintian:${tags:+$'\n'$tags}"
grep -qE '^[EW]: ' <<<"$tags" && fail "lintian reports errors or warnings"

if ((failures)); then
  echo "$failures check(s) of $(basename "$deb") failed"
  exit 1
fi
echo "$(basename "$deb"): contents and metadata as expected"
