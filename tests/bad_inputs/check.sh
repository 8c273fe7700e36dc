#!/usr/bin/env bash
# Runs traj on one bad input and checks what a user sees (docs/development.md "The bad-input corpus").
#   tests/bad_inputs/check.sh TRAJ NAME.json
# NAME.expect holds key=value lines:
#   exit=N            required: the exit code
#   message=TEXT      required: a fragment of the one-line message on stderr
#   args=WORDS        optional: subcommand and options before the file (default "run")
# Checks: the exit code, the fragment, exactly one line on stderr, nothing on
# stdout, no "nan"/"inf" in the message (unless the fragment has them), and
# that with -o FILE no file (nor a temporary one) is left behind.
set -uo pipefail
traj=$1
case_file=$2
dir=$(dirname "$case_file")
name=$(basename "$case_file")
expect="$dir/${name%.json}.expect"
[ -f "$expect" ] || { echo "FAIL: missing $expect"; exit 1; }
want_exit=$(sed -n 's/^exit=//p' "$expect")
want_msg=$(sed -n 's/^message=//p' "$expect")
args=$(sed -n 's/^args=//p' "$expect")
[ -n "$want_exit" ] && [ -n "$want_msg" ] || { echo "FAIL: $expect needs exit= and message="; exit 1; }
read -r -a argv <<<"${args:-run}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if ! eval "$1"; then echo "FAIL: $2"; fail=1; fi; }

cd "$dir"
"$traj" "${argv[@]}" "$name" >"$tmp/out" 2>"$tmp/err" </dev/null
rc=$?
err=$(cat "$tmp/err")
check '[ "$rc" = "$want_exit" ]' "exit code $rc, expected $want_exit"
check '[ ! -s "$tmp/out" ]' "stdout is not empty: $(head -c 200 "$tmp/out")"
check '[ "$(wc -l <"$tmp/err")" = 1 ]' "stderr is not exactly one line"
check '[[ "$err" == *"$want_msg"* ]]' "message lacks the fragment [$want_msg]"
if [[ "$want_msg" != *nan* && "$want_msg" != *inf* ]]; then
  check '! grep -qiwE "nan|inf|-nan|-inf" "$tmp/err"' "message prints a non-finite number"
fi
# The same run into -o: no output file, no temporary left beside it.
mkdir "$tmp/o"
"$traj" "${argv[@]}" "$name" -o "$tmp/o/result" >/dev/null 2>&1 </dev/null
rc2=$?
check '[ "$rc2" = "$want_exit" ]' "with -o: exit code $rc2, expected $want_exit"
check '[ -z "$(ls -A "$tmp/o")" ]' "with -o: left files behind: $(ls -A "$tmp/o")"
if [ "$fail" = 0 ]; then
  echo "ok: $name -> exit $rc: $err"
else
  echo "stderr was: $err"
fi
exit "$fail"
