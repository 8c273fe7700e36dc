#!/bin/bash
# The Debian package: cpack -G DEB builds it from BUILD_DIR; its control fields and
# files are there (dpkg-deb -I, -c); extracted into a scratch root, its traj runs the
# examples it ships (one reading a motor file through examples/data); and apt-get
# resolves its dependencies (a simulation). Usage: check_deb.sh BUILD_DIR
set -euo pipefail
BUILD=$(cd "$1" && pwd)
T=$(mktemp -d "${TMPDIR:-/tmp}/traj_deb.XXXXXX")
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

(cd "$T" && cpack -G DEB --config "$BUILD/CPackConfig.cmake" -B "$T/out" > "$T/cpack.log" 2>&1) ||
  fail "cpack: $(tail -5 "$T/cpack.log")"
deb=$(ls "$T"/out/traj_*.deb)
[ -f "$deb" ] || fail "no traj_*.deb"

dpkg-deb -I "$deb" > "$T/info"
for field in "Package: traj" "Section: science" "Maintainer: " "Description: projectile trajectory"; do
  grep -q "^ *$field" "$T/info" || fail "control: no \"$field\": $(cat "$T/info")"
done
dpkg-deb -c "$deb" > "$T/contents"
for f in ./usr/bin/traj ./usr/share/man/man1/traj.1.gz ./usr/share/traj/data/g1.csv \
         ./usr/share/traj/data/motors/traj_demo_C6.eng ./usr/share/doc/traj/README.md \
         ./usr/share/doc/traj/examples/scenarios/same_level_si.json "./usr/share/doc/traj/examples/data -> " \
         ./usr/include/traj.h ./usr/include/traj/solve.hpp ./usr/include/traj/io/scenario.hpp \
         ./usr/lib/libtraj_core.a ./usr/lib/libtraj_io.a ./usr/lib/libtraj.a "./usr/lib/libtraj.so -> " \
         ./usr/lib/cmake/traj/trajConfig.cmake ./usr/lib/pkgconfig/traj.pc \
         ./usr/lib/python3/dist-packages/traj/__init__.py; do
  grep -qF -- " $f" "$T/contents" || fail "not in the package: $f"
done

root=$T/root
dpkg-deb -x "$deb" "$root"
ex=$root/usr/share/doc/traj/examples
out=$("$root/usr/bin/traj" summary "$ex/scenarios/same_level_si.json") || fail "summary exit $?"
grep -Eq '"range":[0-9]+\.[0-9]+' <<< "$out" || fail "summary: no range number: $out"
out=$(cd "$ex" && "$root/usr/bin/traj" summary scenarios/model_rocket.json) || fail "rocket summary exit $?"
grep -Eq '"range":[0-9.e+-]+' <<< "$out" || fail "rocket summary: no range number: $out"
"$root/usr/bin/traj" summary --help | grep -qF "Examples (in $ex):" || fail "help: the examples directory is not $ex"
# The packaged Python module finds the packaged libtraj.so beside it (docs/library.md "Python").
if command -v python3 > /dev/null; then
  out=$(PYTHONPATH="$root/usr/lib/python3/dist-packages" TRAJ_LIBRARY= python3 -c \
    'import traj; print(traj.library_path); print(traj.summary({"launch": {"speed": 50, "angle": 45}})["range"])') ||
    fail "python3 -c 'import traj' on the package: $out"
  [ "$(sed -n 1p <<< "$out")" = "$root/usr/lib/libtraj.so" ] || fail "the module loads $(sed -n 1p <<< "$out")"
  [ "$(sed -n 2p <<< "$out")" = 255.10204081632648 ] || fail "the module's range: $out"
fi
zcat "$root/usr/share/man/man1/traj.1.gz" | grep -q '^\.TH TRAJ 1' || fail "man page: no .TH"

# lintian (Debian's package checker, when installed: scripts/test.sh installs it): no
# error but the one that waits for the project's licence, no-copyright-file (no
# copyright file can be written before the licence is chosen; docs/development.md "Install").
if command -v lintian > /dev/null; then
  lintian --no-tag-display-limit "$deb" > "$T/lintian" 2>&1 || true
  errors=$(grep '^E: ' "$T/lintian" | grep -v ' no-copyright-file' || true)
  [ -z "$errors" ] || fail "lintian: $errors"
fi

if command -v apt-get > /dev/null; then
  apt-get install --simulate "$deb" > "$T/apt" 2>&1 || fail "apt-get --simulate: $(tail -3 "$T/apt")"
  grep -q '^Inst traj ' "$T/apt" || fail "apt-get --simulate does not install traj: $(tail -3 "$T/apt")"
fi
echo "$(basename "$deb"): $(stat -c %s "$deb") bytes, $(grep -c . "$T/contents") entries;" \
  "$(grep '^ *Depends:' "$T/info" || echo 'no Depends')"
