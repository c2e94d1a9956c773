#!/usr/bin/env bash
# Installs the build into a temporary DESTDIR with the prefix /usr and checks that every file is
# where the menu, the icon theme, the software centre, the MIME database and man look for it,
# and that the installed program runs on its installed scenarios and examples. The validators
# (desktop-file-validate, appstreamcli, man, update-mime-database) run when they are installed;
# scripts/bootstrap.sh installs them. A check left out for a missing tool makes the test SKIPPED
# (exit 77), a failed one FAILED.
#
# check_install.sh BUILD_DIR SOURCE_DIR APP_ID MIME_TYPE VERSION
set -uo pipefail
build=$1 source=$2 id=$3 mime=$4 version=$5

dest=$(mktemp -d)
trap 'rm -rf "$dest"' EXIT
if ! DESTDIR=$dest cmake --install "$build" --prefix /usr >"$dest/install.log" 2>&1; then
  cat "$dest/install.log"
  echo "FAILED: cmake --install"
  exit 1
fi
usr=$dest/usr
failures=0 skipped=()
fail() { echo "FAILED: $*"; failures=$((failures + 1)); }
ok() { echo "ok: $*"; }
need() { command -v "$1" >/dev/null || { skipped+=("$1"); return 1; }; }
file_ok() { [[ -f $usr/$1 ]] && ok "$1" || fail "$1 is not installed"; }

# The program.
[[ -x $usr/bin/zermelo-navigator ]] && ok bin/zermelo-navigator || fail "bin/zermelo-navigator is not an executable"
got=$("$usr/bin/zermelo-navigator" --version 2>&1)
[[ $got == "zermelo-navigator $version" ]] && ok "--version: $got" || fail "--version printed '$got'"

# The menu entry: named by the id, starting the installed program on the file it is given.
desktop=share/applications/$id.desktop
file_ok "$desktop"
entry() { sed -n "s/^$1=//p" "$usr/$desktop"; }
[[ $(entry Exec) == "zermelo-navigator %f" ]] && ok "Exec=$(entry Exec)" || fail "Exec is '$(entry Exec)'"
[[ $(entry Icon) == "$id" ]] && ok "Icon=$id" || fail "Icon is '$(entry Icon)', not $id"
[[ $(entry Categories) == "Education;Science;Math;" ]] || fail "Categories is '$(entry Categories)'"
[[ ";$(entry MimeType)" == *";$mime;"* ]] && ok "MimeType has $mime" || fail "MimeType '$(entry MimeType)' lacks $mime"
if need desktop-file-validate; then
  # Hints pass (Education and Science are both main categories, as the issue asks for).
  out=$(desktop-file-validate "$usr/$desktop" 2>&1)
  [[ $? -eq 0 ]] && ! grep -qE ': (error|warning): ' <<<"$out" && ok "desktop-file-validate${out:+: $out}" \
    || fail "desktop-file-validate: $out"
fi

# The icon: the SVG and every PNG size, each a PNG of its size (width and height at bytes 16..23).
file_ok "share/icons/hicolor/scalable/apps/$id.svg"
for size in 16 22 24 32 48 64 128 256 512; do
  png=share/icons/hicolor/${size}x${size}/apps/$id.png
  if [[ ! -f $usr/$png ]]; then
    fail "$png is not installed"
    continue
  fi
  read -r w h < <(od -An -tu4 --endian=big -j16 -N8 "$usr/$png")
  [[ $(head -c4 "$usr/$png" | od -An -c | tr -d ' ') == '211PNG' && $w == "$size" && $h == "$size" ]] \
    || fail "$png is not a ${size}x${size} PNG (${w}x${h})"
done
ok "hicolor PNGs 16..512"

# The metainfo, launching the menu entry.
metainfo=share/metainfo/$id.metainfo.xml
file_ok "$metainfo"
grep -q "<launchable type=\"desktop-id\">$id.desktop</launchable>" "$usr/$metainfo" || fail "the metainfo does not launch $id.desktop"
grep -q "<release version=\"$version\"" "$usr/$metainfo" || fail "the metainfo has no release $version"
if need appstreamcli; then
  out=$(appstreamcli validate --no-net --no-color "$usr/$metainfo" 2>&1)
  [[ $? -eq 0 ]] && ok "appstreamcli validate: $(tail -n1 <<<"$out")" || fail "appstreamcli validate: $out"
fi

# The MIME type: the database built from the installed XML maps *.zermelo.json to it.
file_ok "share/mime/packages/$id.xml"
if need update-mime-database; then
  cp -r "$usr/share/mime" "$dest/mime" && update-mime-database "$dest/mime" >"$dest/mime.log" 2>&1 \
    || fail "update-mime-database: $(cat "$dest/mime.log")"
  grep -q "^50:$mime:\*\.zermelo\.json$" "$dest/mime/globs2" && grep -q "^$mime application/json$" "$dest/mime/subclasses" \
    && ok "update-mime-database: *.zermelo.json is $mime, a kind of application/json" \
    || fail "the MIME database built from $id.xml lacks *.zermelo.json -> $mime"
fi

# The man page, as man reads it: no warnings, the options and the sections of the include file.
man1=share/man/man1/zermelo-navigator.1.gz
file_ok "$man1"
if need man; then
  page=$(LC_ALL=C.UTF-8 MANWIDTH=80 man --warnings -l "$usr/$man1" 2>"$dest/man.err")
  [[ ! -s $dest/man.err ]] || fail "man warns: $(cat "$dest/man.err")"
  for text in "zermelo-navigator - time-optimal navigation of an airship" "--solve-batch" "EXAMPLES" "FILES" "MIT licence"; do
    tr -s ' \n' ' ' <<<"$page" | grep -qF -- "$text" || fail "the man page lacks '$text'"
  done
  grep -qx "  *calm: w = 0" <<<"$page" || fail "the man page runs the field list together"
  ok "man -l: $(wc -l <<<"$page") lines"
fi

# The scenarios, each a file the installed program solves or renders, and the examples.
n_source=$(find "$source/resources/scenarios" -name '*.json' | wc -l)
n_installed=$(find "$usr/share/zermelo-navigator/scenarios" -name '*.zermelo.json' 2>/dev/null | wc -l)
[[ $n_source -gt 0 && $n_installed -eq $n_source ]] && ok "$n_installed scenarios" || fail "$n_installed of $n_source scenarios installed"
"$usr/bin/zermelo-navigator" --scenario "$usr/share/zermelo-navigator/scenarios/seed-h1-x-axis.zermelo.json" --solve >"$dest/solve.out" 2>&1 \
  && grep -q "Minimum time" "$dest/solve.out" && ok "--solve on an installed scenario" || fail "--solve on seed-h1-x-axis: $(cat "$dest/solve.out")"
examples=$usr/share/zermelo-navigator/examples
"$usr/bin/zermelo-navigator" --scenario "$examples/river-crossing.zermelo.json" --solve >"$dest/river.out" 2>&1 \
  && ok "--solve on examples/river-crossing.zermelo.json" || fail "the river crossing example: $(cat "$dest/river.out")"
rows=$("$usr/bin/zermelo-navigator" --solve-batch "$examples/starts.csv" 2>&1 | grep -c ',ok,')
[[ $rows -eq $(($(wc -l <"$examples/starts.csv") - 1)) ]] && ok "--solve-batch examples/starts.csv: $rows rows" \
  || fail "--solve-batch examples/starts.csv solved $rows rows"

# The package's documentation.
file_ok share/doc/zermelo-navigator/copyright
file_ok share/doc/zermelo-navigator/changelog.gz

if ((failures)); then
  echo "$failures check(s) failed"
  exit 1
fi
if ((${#skipped[@]})); then
  echo "SKIPPED the checks that need: ${skipped[*]} (not installed; scripts/bootstrap.sh installs them)"
  exit 77
fi
echo "all installed files in place"
