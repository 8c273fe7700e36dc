#!/bin/bash
# The C interface under ThreadSanitizer: the libraries under traj.h built with
# -fsanitize=thread in BUILD_DIR (configured here when it is not yet), then threads.c
# calling traj.h from 8 threads at once (scripts/test.sh TRAJ_TSAN=1; docs/development.md
# "Sanitizers"). Usage: check_tsan.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
SRC=$(cd "$1" && pwd)
BUILD=$2
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  cmake -S "$SRC" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" \
    -DTRAJ_TSAN=ON -DTRAJ_BUILD_TESTS=OFF -DTRAJ_LINK=dynamic > /dev/null
fi
cmake --build "$BUILD" --target traj_c
cc -O1 -g -fsanitize=thread -Wall -Wextra -Werror -I"$SRC/src/capi/include" "$SRC/tests/capi/threads.c" \
  -o "$BUILD/capi_threads" "$BUILD/libtraj.a" "$BUILD/libtraj_io.a" "$BUILD/libtraj_core.a" "$BUILD/libtraj_fmt.a" \
  -lstdc++ -lm -pthread
# TSan maps its shadow at fixed addresses: with the kernel's larger mmap randomisation
# it can fail to start, so the program runs without ASLR (setarch -R) where it can.
run=()
setarch "$(uname -m)" -R true 2> /dev/null && run=(setarch "$(uname -m)" -R)
TSAN_OPTIONS="halt_on_error=1 exitcode=66" "${run[@]}" "$BUILD/capi_threads" "$SRC/scenarios/model_rocket.json"
