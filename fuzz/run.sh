#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, ASan+UBSan) into build-fuzz/ and runs one.
#   fuzz/run.sh TARGET [SECONDS | -runs=N] [extra libFuzzer flags...]
# TARGET: scenario, units, cd_table, pipeline or motor (fuzz/fuzz_TARGET.cpp). Default 60 s.
# The corpus grows in build-fuzz/corpus/TARGET (started from scenarios/, data/
# and tests/bad_inputs/); crashes land in build-fuzz/artifacts/TARGET/. The
# last lines printed are libFuzzer's final stats (stat::number_of_executed_units).
# Reproduce a crash: build-fuzz/fuzz/fuzz_TARGET build-fuzz/artifacts/TARGET/crash-...
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:?usage: fuzz/run.sh TARGET [SECONDS|-runs=N]}
limit=${2:-60}
shift $(($# >= 2 ? 2 : 1))
build=${TRAJ_FUZZ_BUILD:-build-fuzz}
if [ ! -f "$build/build.ninja" ]; then
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DTRAJ_FUZZ=ON -DTRAJ_BUILD_TESTS=OFF -DTRAJ_WERROR=ON >/dev/null
fi
ninja -C "$build" "fuzz_$target" >/dev/null
corpus="$build/corpus/$target"
artifacts="$build/artifacts/$target"
mkdir -p "$artifacts"
./fuzz/start_corpus.sh "$target" "$corpus"
case "$limit" in
  -runs=*) budget=("$limit") ;;
  *) budget=("-max_total_time=$limit") ;;
esac
dict=()
dict_name=$target
[ "$target" = pipeline ] && dict_name=scenario  # same input language
[ -f "fuzz/$dict_name.dict" ] && dict=("-dict=fuzz/$dict_name.dict")
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
exec "$build/fuzz/fuzz_$target" "$corpus" "${budget[@]}" "${dict[@]}" -timeout=10 -rss_limit_mb=2048 \
  -max_len=8192 -print_final_stats=1 -artifact_prefix="$artifacts/" "$@"
