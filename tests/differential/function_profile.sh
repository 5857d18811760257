#!/usr/bin/env bash
# --profile-functions: the known hot function comes first with its exact call count, the table's
# totals equal --stats, two runs give the same bytes, and without timing cycles = instructions.
#   function_profile.sh CLI HOT_FUNCTION_PROGRAM
set -u
cli=$1 prog=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "function profile: $*"; cat "$tmp/p1.txt"; exit 1; }
"$cli" emu --profile-functions "$tmp/p1.txt" --stats "$tmp/s.json" "$prog" >/dev/null || exit 1
"$cli" emu --profile-functions "$tmp/p2.txt" --profile-blocks "$tmp/b.txt" "$prog" >/dev/null ||
  exit 1
"$cli" emu --timing off --profile-functions "$tmp/off.txt" "$prog" >/dev/null || exit 1
cmp -s "$tmp/p1.txt" "$tmp/p2.txt" || fail "two runs differ"
stat_of() { sed -n "s/^ *\"$1\": \([0-9]*\),\$/\1/p" "$tmp/s.json"; }
total_of() { sed -n "s/^# total instructions \([0-9]*\), cycles \([0-9]*\),.*/\\$2/p" "$1"; }
[ "$(total_of "$tmp/p1.txt" 1)" = "$(stat_of instructions)" ] || fail "instructions != --stats"
[ "$(total_of "$tmp/p1.txt" 2)" = "$(stat_of cycles)" ] || fail "cycles != --stats"
# First data row (line 4): instructions, %, cycles, %, cpi, calls, address, name.
read -r insn pct cycles cpct cpi calls addr name < <(sed -n 4p "$tmp/p1.txt")
[ "$name" = hot_loop ] || fail "top function is '$name', not hot_loop"
[ "$calls" = 1000 ] || fail "hot_loop called $calls times, not 1000"
awk -v p="$pct" 'BEGIN { exit !(p > 90) }' || fail "hot_loop holds only $pct % of instructions"
grep -q $'\t1\t[0-9a-f]*\tcold_once$' "$tmp/p1.txt" || fail "cold_once not listed with 1 call"
read -r insn pct cycles rest < <(sed -n 4p "$tmp/off.txt")
[ "$insn" = "$cycles" ] || fail "--timing off: cycles $cycles != instructions $insn"
# The block profile: hot_loop's loop body runs for each of the 1000 calls the same number of
# times, at least 499 (1000 iterations, unrolled by at most 2 with one peeled off).
awk -F'\t' '$6 ~ /^hot_loop\+/ && $3 >= 499000 && $3 % 1000 == 0 { found = 1 }
             END { exit !found }' "$tmp/b.txt" || { cat "$tmp/b.txt"; fail "no hot_loop loop block"; }
head -5 "$tmp/p1.txt"
echo "function profile ok"
