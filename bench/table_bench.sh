#!/usr/bin/env bash
# Process time of a 1000-yd range table against the process time of
# `traj --version` (start-up alone): the .308 168 gr G1 table every 100 yd,
# with its 100-yd zero solved when the scenario is read. The goal is a ratio
# within 1.5. Each command runs N times in a row, in R rounds alternating the
# two; the figure is the smallest round's mean user + system time per run
# (the least disturbed by other load), and the load averages are printed;
# with valgrind installed, the instruction counts too.
# Usage: bench/table_bench.sh [path/to/traj] [N] [R]
set -euo pipefail
TRAJ=${1:-build/traj}
N=${2:-500}
R=${3:-5}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
SCEN=$ROOT/scenarios/rifle_308_g1.json
table=("$TRAJ" table "$SCEN" --every "100 yd" --to "1000 yd")
version=("$TRAJ" --version)
"${table[@]}" > /dev/null  # fails here if the table does
test "$("${table[@]}" | wc -l)" -eq 11

# Mean process time (user + system, children) per run of "$@", in ms, over N runs.
per_run() {
  local me=$BASHPID t0 t1  # the shell running the loop (per_run runs in a subshell of its own)
  t0=$(awk '{print $16 + $17}' "/proc/$me/stat")  # its children's cutime + cstime, clock ticks
  for ((i = 0; i < N; i++)); do "$@" > /dev/null; done
  t1=$(awk '{print $16 + $17}' "/proc/$me/stat")
  awk -v a="$t0" -v b="$t1" -v n="$N" -v hz="$(getconf CLK_TCK)" 'BEGIN { printf "%.4f", (b - a) / hz / n * 1000 }'
}

echo "machine: $(nproc) cores, load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
best_t=1e9 best_v=1e9
for ((r = 1; r <= R; r++)); do
  v=$(per_run "${version[@]}")
  t=$(per_run "${table[@]}")
  echo "round $r: traj --version $v ms, traj table $t ms per run"
  best_v=$(awk -v a="$best_v" -v b="$v" 'BEGIN { print (b < a ? b : a) }')
  best_t=$(awk -v a="$best_t" -v b="$t" 'BEGIN { print (b < a ? b : a) }')
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
awk -v t="$best_t" -v v="$best_v" 'BEGIN { printf "best: table %.3f ms, --version %.3f ms, ratio %.2f (goal <= 1.5)\n", t, v, t / v }'

# Instructions (user space, the dynamic loader included), which load does not
# disturb: valgrind's callgrind when installed.
if command -v valgrind > /dev/null; then
  ir() {
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 > /dev/null |
      awk '/Collected/ { gsub(",", "", $NF); print $NF }'
  }
  it=$(ir "${table[@]}")
  iv=$(ir "${version[@]}")
  awk -v t="$it" -v v="$iv" 'BEGIN { printf "instructions: table %d, --version %d, ratio %.2f\n", t, v, t / v }'
fi
