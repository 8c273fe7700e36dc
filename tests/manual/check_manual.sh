#!/bin/bash
# traj's manual: the man page and the help's examples (src/cli/manual.cpp).
# Usage: check_manual.sh TRAJ SOURCE_DIR MANPAGE MODE
#   manpage:  MANPAGE renders with groff -man -ww without a warning, and names every
#             option of every subcommand its --help lists (and every example)
#   examples: every subcommand the "unknown subcommand" line lists has two examples,
#             its --help ends with them, and each runs (from a directory holding
#             scenarios/ and data/, as an installed examples directory does) with exit 0
#             and output
set -euo pipefail
TRAJ=$(cd "$(dirname "$1")" && pwd)/$(basename "$1") SRC=$(cd "$2" && pwd) PAGE=$3 MODE=$4
T=$(mktemp -d "${TMPDIR:-/tmp}/traj_manual.XXXXXX")
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# "traj: unknown subcommand "?" (subcommands: run, summary, ...)": the listed ones.
subs=$("$TRAJ" '?' 2>&1 >/dev/null | sed -n 's/.*(subcommands: \(.*\))$/\1/p' | tr -d ,; true)
[ -n "$subs" ] || fail "no subcommand list in the unknown-subcommand line"
"$TRAJ" manpage --examples > "$T/examples"
[ -s "$T/examples" ] || fail "traj manpage --examples printed nothing"

case $MODE in
manpage)
  command -v groff > /dev/null || fail "groff not installed (apt-get install groff-base)"
  groff -man -Tutf8 -ww "$PAGE" 2> "$T/warnings" | col -b > "$T/page.txt"
  [ ! -s "$T/warnings" ] || fail "groff warns on $PAGE: $(head -3 "$T/warnings")"
  grep -q '^EXIT STATUS' "$T/page.txt" || fail "no EXIT STATUS section"
  n=0
  for s in $subs; do
    grep -q "^   traj $s\$" "$T/page.txt" || fail "no section for traj $s"
    # The option names of the help's Options: block, and the man page's section of $s.
    "$TRAJ" "$s" --help | sed -n '/^Options:/,/^$/p' | grep -o -- '^ *-[-a-z,]*' | tr ', ' '\n\n' | grep . > "$T/opts"
    sed -n "/^   traj $s\$/,/^   traj /p" "$T/page.txt" > "$T/section"
    grep -oE -- '(^|[ ,])-[-a-z]+' "$T/section" | tr -d ' ,' | sort -u > "$T/named"
    missing=$(sort -u "$T/opts" | comm -23 - "$T/named")
    [ -z "$missing" ] || fail "traj $s: not in its man page section:" $missing
    n=$((n + $(wc -l < "$T/opts")))
  done
  while IFS= read -r cmd; do
    grep -qF -- "$cmd" "$T/page.txt" || fail "example not in the man page: $cmd"
  done < "$T/examples"
  [ "$n" -ge 50 ] || fail "only $n options found in the help texts"
  echo "man page: $n options, $(wc -l < "$T/examples") examples"
  ;;
examples)
  for s in $subs; do
    grep -E "^traj $s( |\$)" "$T/examples" > "$T/mine" || true
    [ "$(wc -l < "$T/mine")" -eq 2 ] || fail "traj $s: $(wc -l < "$T/mine") examples, expected two"
    "$TRAJ" "$s" --help | tail -n 4 | sed -n 's/^  \([^ ]\)/\1/p' > "$T/footer"
    cmp -s "$T/mine" "$T/footer" || fail "traj $s --help does not end with its examples: $(cat "$T/footer")"
  done
  mkdir "$T/run"
  ln -s "$SRC/scenarios" "$T/run/scenarios"
  ln -s "$SRC/data" "$T/run/data"
  traj() { "$TRAJ" "$@"; }
  while IFS= read -r cmd; do
    rc=0
    (cd "$T/run" && eval "$cmd") > "$T/out" 2> "$T/err" || rc=$?
    [ "$rc" -eq 0 ] || fail "exit $rc: $cmd: $(head -2 "$T/err")"
    [ -s "$T/out" ] || [ -n "$(find "$T/run" -maxdepth 1 -type f)" ] || fail "no output: $cmd"
    find "$T/run" -maxdepth 1 -type f -delete
  done < "$T/examples"
  echo "$(wc -l < "$T/examples") examples ran"
  ;;
*) fail "mode $MODE: expected manpage or examples" ;;
esac
