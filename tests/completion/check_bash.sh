#!/usr/bin/env bash
# The generated bash completion (ctest completion.bash): sources the script,
# sets COMP_WORDS/COMP_CWORD as bash does for a command line
# (split at = and :, COMP_WORDBREAKS) and checks COMPREPLY. With zsh installed,
# the zsh script is also checked for syntax.
#   tests/completion/check_bash.sh build/completions/traj.bash build/completions/_traj
set -uo pipefail
script=$1
zsh_script=${2:-}
fail=0

source "$script" || { echo "FAIL: cannot source $script"; exit 1; }

# complete_line WORD... : the candidates for the last word, one a line, sorted.
complete_line() {
  COMP_WORDS=("$@")
  COMP_CWORD=$(($# - 1))
  _traj
  printf "%s\n" "${COMPREPLY[@]}" | sort
}

# expect "WHAT" "WORDS" "WANTED..." : every wanted line is among the candidates (and "!X": X is not).
expect() {
  local what=$1 words=$2 got
  shift 2
  read -r -a argv <<<"$words"
  # a trailing empty word (the cursor after a space) is written as ''
  [[ $words == *"''" ]] && argv[-1]=""
  got=$(complete_line "${argv[@]}")
  local before=$fail
  for want in "$@"; do
    if [[ $want == !* ]]; then
      if grep -qxF -- "${want#!}" <<<"$got"; then echo "FAIL: $what: offers ${want#!}"; fail=1; fi
    elif ! grep -qxF -- "$want" <<<"$got"; then
      echo "FAIL: $what: no $want among: $(tr '\n' ' ' <<<"$got")"
      fail=1
    fi
  done
  ((fail == before)) && echo "ok: $what -> $(wc -l <<<"$got") candidates"
}

expect "subcommands" "traj ''" run summary sweep montecarlo schema help '!completion'
expect "subcommands by prefix" "traj s" summary sweep schema '!run'
expect "an option of run" "traj run --fo" --format '!--set'
expect "run's options" "traj run -" --set --solver --format --interval -o --output
expect "--format values" "traj run --format ''" csv json
expect "--format= values" "traj summary --format = j" json '!csv'
expect "--solver values" "traj run --solver ''" auto analytic numeric
expect "--units values" "traj plot --units e" english '!si'
expect "--set keys" "traj run --set launch.sp" launch.speed=
expect "--set spin.model= values" "traj run --set spin.model = ''" kutta_sphere kutta_cylinder cl nathan sawicki ferguson
expect "--set spin.model=f values" "traj run --set spin.model = f" ferguson '!nathan'
expect "--set units= values" "traj summary --set units = ''" si english
expect "--set solver.method= values" "traj run --set solver.method = d" dop853 dopri5 '!rk4'
expect "--set a boolean" "traj run --set solver.numeric = ''" true false
expect "--set an array member" "traj run --set recovery.1.deploy = a" apogee '!ejection'
expect "--vary-normal launch. keys" "traj montecarlo --vary-normal launch." launch.speed= launch.angle= \
  launch.height= '!launch.velocity=' '!drag.cd='
expect "--vary keys" "traj sweep --vary drag.c" drag.cd= drag.cd_scale= '!drag.cd_table='
expect "--vary-uniform keys" "traj montecarlo --vary-uniform rocket.stages.0.d" rocket.stages.0.dry_mass=
expect "help's subcommand" "traj help ''" run table schema
expect "-o takes a file" "traj schema -o /" /etc /tmp

if [[ -n $zsh_script ]] && command -v zsh >/dev/null; then
  if zsh -n "$zsh_script"; then echo "ok: zsh -n $zsh_script"; else echo "FAIL: zsh -n $zsh_script"; fail=1; fi
fi
exit "$fail"
