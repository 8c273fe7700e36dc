#!/usr/bin/env bash
# Seeds fuzz corpora from the repository's own inputs: scenarios/, data/ and
# tests/bad_inputs/. Usage: fuzz/start_corpus.sh TARGET DIR  (DIR is created;
# generated corpora are not committed).
set -euo pipefail
cd "$(dirname "$0")/.."
target=$1
dir=$2
mkdir -p "$dir"
copy() { for f in "$@"; do [ -f "$f" ] && cp "$f" "$dir/seed_$(basename "$f")"; done; return 0; }
shopt -s nullglob
case "$target" in
  scenario | pipeline)
    copy scenarios/*.json tests/bad_inputs/*.json
    # The first line of a fuzz_scenario input is a --set override.
    printf 'launch.angle=30\n{"launch":{"speed":"190 ft/s"},"units":"english"}' >"$dir/seed_set_angle"
    printf 'drag.cd=0.47\n{"launch":{"speed":50,"angle":45},"body":{"mass":1,"diameter":0.1},"drag":{"cd":1}}' \
      >"$dir/seed_set_cd"
    printf '{"launch":{"speed":50,"angle":45},"body":{"mass":0.145,"diameter":0.074},"drag":{"cd":"smooth_sphere"},"atmosphere":{"model":"isa","site_altitude":1600},"wind":{"layers":[{"altitude":0,"velocity":[3,0,1]},{"altitude":20,"velocity":[6,0,0]}]},"solver":{"max_time":20}}' \
      >"$dir/seed_isa_wind"
    printf '{"launch":{"speed":30,"angle":60,"height":5},"target":{"height":2},"body":{"weight":"0.32 lb","radius":"1.44 in"},"drag":{"linear":0.01},"solver":{"method":"rk4","dt":0.01}}' \
      >"$dir/seed_linear_rk4"
    ;;
  cd_table)
    copy data/*.csv data/*.txt tests/bad_inputs/tables/*.csv
    printf 're,cd\n1,24\n10,4\n100,1.1\n1000,0.47\n1e5,0.47\n3e5,0.1\n' >"$dir/seed_basic"
    printf '# Re Cd\n1e2\t1.0\n1e3\t0.5 # comment\n' >"$dir/seed_tabs"
    ;;
  units)
    # First byte: dimension (mod the number of dimensions, 20) and unit system; the rest is the text.
    i=0
    for q in "190 ft/s" "2.88in" "45 deg" "3000 rpm" "0.32 lb" "1e-3 kg/m^3" "+5 mph" "12 cSt" "1.8e-5 Pa*s" \
      "9.8 m/s^2" "-3 K" "59 degF" "29.92 inHg" "50 %" "0.305 lb/in^2" "10 N*s" "0.5 slug/s" "1 in^2" "1e308 mi" "nan m" "inf" "0x1p3 m"; do
      for d in 'A' 'Q'; do printf '%s%s' "$d" "$q" >"$dir/seed_$((i++))"; done
    done
    ;;
  motor)
    # First byte: even = .eng, odd = .rse. Seeds: the project's demo motor, the
    # damaged motors of the tests, and the real published curves in ../shared/motors.
    i=0
    for f in data/motors/*.eng ../shared/motors/*.eng; do
      [ -f "$f" ] && { printf 'E'; cat "$f"; } >"$dir/seed_eng_$((i++))"
    done
    for f in ../shared/motors/*.rse; do
      [ -f "$f" ] && { printf 'R'; cat "$f"; } >"$dir/seed_rse_$((i++))"
    done
    printf 'Ebad 18 70 P 0.01 0.02 X\n0.1 5\n0.05 6\n' >"$dir/seed_nonmonotonic"
    ;;
  *) echo "unknown target $target (scenario, units, cd_table, pipeline, motor)" >&2; exit 2 ;;
esac
