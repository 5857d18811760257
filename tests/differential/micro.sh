#!/usr/bin/env bash
# Timing micro-benchmark: cycles per loop iteration of MODE must be EXPECTED within TOLERANCE.
# Runs the loop 1000 and 101000 times and divides the cycle difference by 100000, so start-up,
# argument parsing and exit cancel out (to well under 0.001 cycle per iteration).
#   micro.sh CLI MICRO_PROGRAM MODE EXPECTED TOLERANCE [PROFILE]
set -u
cli=$1 prog=$2 mode=$3 expected=$4 tolerance=$5 profile=${6:-rad750-200}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for n in 1000 101000; do
  if ! "$cli" emu --profile "$profile" --stats "$tmp/$n.json" "$prog" "$mode" "$n"; then
    echo "micro $mode: run with $n iterations failed"; exit 1
  fi
done
cycles() { sed -n 's/^ *"cycles": \([0-9]*\),$/\1/p' "$1"; }
c1=$(cycles "$tmp/1000.json") c2=$(cycles "$tmp/101000.json")
awk -v c1="$c1" -v c2="$c2" -v e="$expected" -v t="$tolerance" -v m="$mode" 'BEGIN {
  per = (c2 - c1) / 100000.0; d = per - e; if (d < 0) d = -d;
  printf "%s: %.3f cycles/iteration, expected %s +- %s\n", m, per, e, t;
  exit (d <= t) ? 0 : 1 }'
