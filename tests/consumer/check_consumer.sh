#!/bin/bash
# The installed library (docs/library.md): `cmake --install BUILD_DIR --prefix` into a
# scratch prefix, then programs built against that prefix alone: consumer.cpp through
# find_package(traj) (this directory's CMakeLists.txt) with consumer.c on the static C
# library traj::c, consumer.c again through pkg-config (libtraj.so), and docs/library.md's
# examples. Each flies the book's Table 6-1 shot against the closed form; the C one
# checks error messages too. Only the consumers are compiled here; the libraries are
# the build's own.
# Usage: check_consumer.sh BUILD_DIR SOURCE_DIR CC
set -euo pipefail
BUILD=$(cd "$1" && pwd)
SRC=$(cd "$2" && pwd)
CC=${3:-cc}
T=$(mktemp -d "${TMPDIR:-/tmp}/traj_consumer.XXXXXX")
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$BUILD" --prefix "$T/prefix" > "$T/install.log" 2>&1 || fail "install: $(tail -5 "$T/install.log")"
for f in include/traj.h include/traj/solve.hpp include/traj/io/scenario.hpp lib/cmake/traj/trajConfig.cmake \
         lib/pkgconfig/traj.pc; do
  [ -f "$T/prefix/$f" ] || fail "not installed: $f"
done

# C++: find_package(traj CONFIG REQUIRED), traj::io.
gen=()
command -v ninja > /dev/null && gen=(-G Ninja)
cmake -S "$SRC/tests/consumer" -B "$T/cxx" "${gen[@]}" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$T/prefix" \
  > "$T/cxx.log" 2>&1 || fail "configure: $(tail -20 "$T/cxx.log")"
cmake --build "$T/cxx" > "$T/cxx.log" 2>&1 || fail "build: $(tail -20 "$T/cxx.log")"
"$T/cxx/consumer" || fail "the C++ consumer exits $?"
"$T/cxx/c_consumer_static" || fail "the C consumer on libtraj.a exits $?"

# C: pkg-config only (libtraj.so; the rpath stands for an install in the linker's path).
export PKG_CONFIG_PATH="$T/prefix/lib/pkgconfig"
read -r -a flags <<< "$(pkg-config --cflags --libs traj)"
flags+=("-Wl,-rpath,$T/prefix/lib")
"$CC" -std=c11 -Wall -Wextra -Wpedantic -Werror "$SRC/tests/consumer/consumer.c" -o "$T/c_consumer" "${flags[@]}" \
  -lm 2> "$T/c.log" || fail "cc $(cat "$T/c.log")"
"$T/c_consumer" || fail "the C consumer exits $?"
# docs/library.md's examples, each block after a "<!-- consumer: NAME -->" line, as NAME:
# its CMake project and C++ program, and its C game loop through pkg-config.
mkdir -p "$T/doc"
awk -v dir="$T/doc" '
  /^<!-- consumer: / { name = $3; want = 1; next }
  want && /^```/ && !inside { inside = 1; file = dir "/" name; printf "" > file; next }
  inside && /^```/ { inside = 0; want = 0; close(file); next }
  inside { print >> file }
' "$SRC/docs/library.md"
for f in CMakeLists.txt range_check.cpp game_loop.c; do
  [ -s "$T/doc/$f" ] || fail "docs/library.md: no example $f"
done
cmake -S "$T/doc" -B "$T/doc/build" "${gen[@]}" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$T/prefix" \
  > "$T/doc.log" 2>&1 || fail "docs/library.md CMake example: $(tail -20 "$T/doc.log")"
cmake --build "$T/doc/build" > "$T/doc.log" 2>&1 || fail "docs/library.md range_check.cpp: $(tail -20 "$T/doc.log")"
"$T/doc/build/range_check" || fail "docs/library.md range_check exits $?"
"$CC" -O2 -Wall -Wextra -Werror "$T/doc/game_loop.c" -o "$T/game_loop" "${flags[@]}" -lm 2> "$T/c.log" ||
  fail "docs/library.md game_loop.c: $(cat "$T/c.log")"
"$T/game_loop" || fail "docs/library.md game_loop exits $?"
echo "consumers: find_package and pkg-config ($(pkg-config --modversion traj)) built and ran"
