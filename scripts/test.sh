#!/usr/bin/env bash
# Builds traj and runs the whole test suite (README's second command; .ci/run calls it):
# once in build/ (Release, with the benchmarks), then again in build-asan/ under
# AddressSanitizer + UndefinedBehaviorSanitizer (docs/development.md "Sanitizers"),
# then the C interface from 8 threads under ThreadSanitizer in build-tsan/
# (tests/capi/check_tsan.sh), then the libFuzzer targets, built with clang-14 in
# build-fuzz/, each for a smoke run of 20000 inputs from its start corpus
# (docs/development.md "Fuzzing"). TRAJ_SKIP_ASAN=1 skips the sanitizer pass,
# TRAJ_SKIP_TSAN=1 the ThreadSanitizer check and TRAJ_SKIP_FUZZ=1 the fuzz smoke
# (a quick local run).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/deps.sh libbenchmark-dev libboost-dev libxml2-utils chromium python3 python3-scipy python3-jsonschema \
  parallel gnuplot-nox groff-base lintian clang-14 libclang-rt-14-dev
jobs=$(nproc)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DTRAJ_WERROR=ON -DTRAJ_BUILD_BENCH=ON >/dev/null
cmake --build build -j "$jobs"
ctest --test-dir build -j "$jobs" --output-on-failure

if [ "${TRAJ_SKIP_ASAN:-0}" != 1 ]; then
  export ASAN_OPTIONS=detect_leaks=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  # -O1: half the compile time of -O3 under the sanitizers (measured on one CLI source, 21 s
  # against 39 s), which keeps the whole of .ci/run within its 30 minutes on 2 cores.
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" \
    -DTRAJ_WERROR=ON -DTRAJ_SANITIZE=ON >/dev/null
  cmake --build build-asan -j "$jobs"
  # The documentation and manual examples are checked once, in the Release
  # pass: under the sanitizers each of their ~130 traj starts costs 0.3 s, and
  # they test the docs, not memory safety (the CLI suites run here). So is the
  # progress line's test: it sweeps until 4 % of 3 million points have passed,
  # 1.5 s in Release and 87 s under the sanitizers (measured in .ci/run).
  ctest --test-dir build-asan -j "$jobs" --output-on-failure -E '^(doc_examples|manual\.examples|ProgressTest\..*)$'
fi

# The C interface from 8 threads at once under ThreadSanitizer (docs/development.md
# "Sanitizers"): the libraries under traj.h only, in build-tsan/.
if [ "${TRAJ_SKIP_TSAN:-0}" != 1 ]; then
  bash tests/capi/check_tsan.sh . build-tsan
fi

if [ "${TRAJ_SKIP_FUZZ:-0}" != 1 ]; then
  # The fuzz targets build only with clang: this also keeps the code clang-clean, which
  # GCC alone does not check (clang 14 takes no double template argument, for one).
  # A smoke run, not a campaign: a crash or a broken oracle fails it.
  mkdir -p build-fuzz
  for target in pipeline scenario units cd_table motor; do
    log="build-fuzz/smoke-$target.log"
    ./fuzz/run.sh "$target" -runs=20000 >"$log" 2>&1 || { tail -n 30 "$log"; exit 1; }
    grep -h "stat::number_of_executed_units" "$log" | sed "s/^/fuzz $target: /"
  done
fi
