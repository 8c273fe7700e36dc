#!/usr/bin/env bash
# Benchmarks in one run (not a test): start-up against /bin/true, JSON Lines
# summaries/s on one core and on all, Monte Carlo samples/s, and the engine
# table of the Google Benchmark binary (-DTRAJ_BUILD_BENCH=ON). Prints the
# load average with each figure: run it on an idle machine.
# Usage: bench/run_all.sh [build dir] (default: build)
set -euo pipefail
BUILD=${1:-build}
TRAJ=$BUILD/traj
[ -x "$TRAJ" ] || { echo "bench/run_all.sh: no $TRAJ (build first)" >&2; exit 2; }
DIR=$(mktemp -d "${TMPDIR:-/tmp}/traj_bench.XXXXXX")
trap 'rm -rf "$DIR"' EXIT

GOLF='{"name":"spin_golf","body":{"mass":0.0459,"diameter":0.0427},"drag":{"cd":0.25},"launch":{"speed":70,"angle":12},"spin":{"rate":300,"model":"nathan"},"wind":[0,0,3]}'
echo "$GOLF" > "$DIR/one.json"
awk -v n=20000 -v line="$GOLF" 'BEGIN { for (i = 0; i < n; i++) print line }' > "$DIR/golf.jsonl"

now() { date +%s%N; }
TIMEFORMAT='%R %U %S'
# report WHAT COUNT UNIT JOBS WALL USER SYS: the rate by wall time, and per CPU second (less load-dependent).
report() {
  awk -v what="$1" -v n="$2" -v unit="$3" -v j="$4" -v w="$5" -v u="$6" -v s="$7" -v c="$(nproc)" -v l="$(load)" 'BEGIN {
    printf "%s (%s): %.0f %s/s wall, %.0f per CPU second (%.2f us each)  (load %s)\n", what,
      j == 1 ? "one core" : c " cores", n / w, unit, n / (u + s), (u + s) * 1e6 / n, l }'
}
load() { cut -d' ' -f1 /proc/loadavg; }
echo "traj $("$TRAJ" --version | cut -d' ' -f2), $(nproc) cores, $(uname -m)"

# Start-up: N runs of each, interleaved in rounds so load changes hit both alike.
N=${TRAJ_BENCH_STARTUP_RUNS:-500}
t_true=0 t_traj=0
for round in 1 2 3 4 5; do
  a=$(now); for ((i = 0; i < N / 5; i++)); do /bin/true; done; b=$(now)
  for ((i = 0; i < N / 5; i++)); do "$TRAJ" summary "$DIR/one.json" > /dev/null; done; c=$(now)
  t_true=$((t_true + b - a)) t_traj=$((t_traj + c - b))
done
awk -v t="$t_true" -v s="$t_traj" -v n="$N" -v l="$(load)" 'BEGIN {
  printf "start-up: /bin/true %.3f ms, traj summary one.json %.3f ms: %.2fx  (load %s)\n", t / n / 1e6, s / n / 1e6, s / t, l }'

# JSON Lines: 20 000 spin-golf scenarios -> summaries.
for j in 1 0; do
  cpu=$( { time "$TRAJ" summary -j$j - < "$DIR/golf.jsonl" > "$DIR/out.jsonl"; } 2>&1 )
  test "$(wc -l < "$DIR/out.jsonl")" -eq 20000
  report "summary -j$j" 20000 summaries $j $cpu
done

# Monte Carlo: 400 000 samples of the spin golf shot, two normal inputs.
for j in 1 0; do
  cpu=$( { time "$TRAJ" montecarlo "$DIR/one.json" --samples 400000 -j$j \
    --vary-normal launch.speed=70,1.5 --vary-normal launch.angle=12,0.5 > /dev/null; } 2>&1 )
  report "montecarlo -j$j" 400000 samples $j $cpu
done

# Monte Carlo of the issue's other two cases: the shipped 6.5 CM G7 rifle to its
# 1000 yd target (zeroed once, muzzle velocity and wind varied), and the dual-deploy
# rocket in wind (wind speed and thrust varied).
SRC=$(cd "$(dirname "$0")/.." && pwd)
for j in 1 0; do
  cpu=$( { time "$TRAJ" montecarlo "$SRC/scenarios/rifle_65cm_g7.json" --samples 40000 -j$j \
    --set wind.speed=10 --set wind.from=90 --vary-normal launch.speed=2710,10 --vary-normal wind.speed=10,2 \
    > /dev/null 2>&1; } 2>&1 )
  report "montecarlo rifle_65cm_g7 -j$j" 40000 samples $j $cpu
  cpu=$( { time "$TRAJ" montecarlo "$SRC/scenarios/dual_deploy_m1670.json" --samples 4000 -j$j \
    --vary-normal wind.speed=5,1 --vary-normal rocket.thrust_scale=1,0.03 > /dev/null 2>&1; } 2>&1 )
  report "montecarlo dual_deploy_m1670 -j$j" 4000 samples $j $cpu
done

# The engine table: time per trajectory, RHS evaluations, range error.
if [ -x "$BUILD/bench/traj_bench" ]; then
  echo "engine (load $(load)):"
  "$BUILD/bench/traj_bench" --benchmark_min_time=0.2 2> /dev/null
else
  echo "engine: no $BUILD/bench/traj_bench (configure with -DTRAJ_BUILD_BENCH=ON)"
fi
