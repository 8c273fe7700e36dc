#!/bin/sh
# --shard: the shards' outputs concatenated in K order equal the single run
# byte for byte. Usage: check_shards.sh TRAJ SCENARIO MODE
#   parallel: four sweep shards (CSV and JSON Lines) and four Monte Carlo
#             sample shards through GNU parallel (exit 77 when it is absent)
#   auto:     --shard auto from Slurm and Kubernetes variables; none set: exit 2
set -eu
TRAJ=$1 SC=$2 MODE=$3
T=$(mktemp -d "${TMPDIR:-/tmp}/traj_shard.XXXXXX")
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
unset SLURM_ARRAY_TASK_ID SLURM_ARRAY_TASK_COUNT SLURM_ARRAY_TASK_MIN SLURM_ARRAY_TASK_STEP JOB_COMPLETION_INDEX JOB_COMPLETIONS
SWEEP="sweep $SC --vary launch.angle=5:85:1 --vary launch.speed=40,50,60"   # 243 points: shards of 60 and 61
MC="montecarlo $SC --samples 1001 --vary-normal launch.speed=50,1.5 --samples-format csv"

case $MODE in
parallel)
  command -v parallel > /dev/null || { echo "GNU parallel not installed: skipped"; exit 77; }
  for fmt in csv json; do
    "$TRAJ" $SWEEP --format $fmt > "$T/single.$fmt"
    parallel -k "$TRAJ" $SWEEP --format $fmt --shard {}/4 ::: 0 1 2 3 > "$T/merged.$fmt"
    cmp "$T/single.$fmt" "$T/merged.$fmt" || fail "sweep --format $fmt: 4 shards differ from the single run"
    [ "$(wc -l < "$T/single.$fmt")" -ge 243 ] || fail "sweep --format $fmt: too few lines"
  done
  "$TRAJ" $MC --samples-out "$T/single.samples" > /dev/null
  parallel -k "$TRAJ" $MC --shard {}/4 --samples-out "$T/s{}.samples" ::: 0 1 2 3 > /dev/null
  # The single run's records but for each one's shard column (K/4 there, 0/1 here)
  cat "$T/s0.samples" "$T/s1.samples" "$T/s2.samples" "$T/s3.samples" | sed 's|,[0-3]/4,|,0/1,|' > "$T/merged.samples"
  cmp "$T/single.samples" "$T/merged.samples" || fail "montecarlo: 4 sample shards differ from the single run"
  [ "$(wc -l < "$T/single.samples")" -eq 1002 ] || fail "montecarlo: expected a header and 1001 samples"
  ;;
auto)
  "$TRAJ" $SWEEP --format json > "$T/single"
  : > "$T/slurm"; : > "$T/k8s"
  for id in 3 4 5; do  # an array --array=3-5: TASK_MIN is 3
    SLURM_ARRAY_TASK_ID=$id SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_MIN=3 "$TRAJ" $SWEEP --format json --shard auto >> "$T/slurm"
  done
  cmp "$T/single" "$T/slurm" || fail "--shard auto (Slurm) differs from the single run"
  for i in 0 1; do
    JOB_COMPLETION_INDEX=$i JOB_COMPLETIONS=2 "$TRAJ" $SWEEP --format json --shard auto >> "$T/k8s"
  done
  cmp "$T/single" "$T/k8s" || fail "--shard auto (Kubernetes) differs from the single run"
  s=$(SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=4 "$TRAJ" $MC --shard auto | grep -o '"shard":"[^"]*"')
  [ "$s" = '"shard":"1/4"' ] || fail "montecarlo --shard auto: got $s"
  for cmd in "$SWEEP" "$MC"; do
    rc=0
    "$TRAJ" $cmd --shard auto > "$T/out" 2> "$T/err" || rc=$?
    [ $rc -eq 2 ] || fail "--shard auto without variables: exit $rc, expected 2"
    [ "$(wc -l < "$T/err")" -eq 1 ] || fail "--shard auto without variables: not one line"
    grep -q "SLURM_ARRAY_TASK_ID" "$T/err" && grep -q "JOB_COMPLETION_INDEX" "$T/err" || fail "message: $(cat "$T/err")"
    [ ! -s "$T/out" ] || fail "--shard auto without variables: partial output"
  done
  rc=0
  SLURM_ARRAY_TASK_ID=7 SLURM_ARRAY_TASK_COUNT=4 "$TRAJ" $SWEEP --shard auto > /dev/null 2> "$T/err" || rc=$?
  [ $rc -eq 2 ] || fail "task 7 of 4: exit $rc, expected 2"
  ;;
*) fail "mode $MODE" ;;
esac
echo ok
