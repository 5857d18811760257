#!/usr/bin/env bash
# Limits and signals: --max-instructions and --max-seconds stop a run with exit code 124 and a
# message naming the limit; SIGINT and SIGTERM stop it with 130 / 143, and --stats is written
# marked incomplete in every case.
#   limits_signals.sh CLI LONG_PROGRAM
set -u
cli=$1 prog=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
key() { sed -n "s/^ *\"$2\": \(.*\),\{0,1\}$/\1/p" "$1" | sed 's/,$//'; }

"$cli" emu --max-instructions 100000 --stats "$tmp/i.json" "$prog" >/dev/null 2>"$tmp/i.err"
rc=$?
[ "$rc" = 124 ] || fail "--max-instructions: exit $rc, expected 124"
grep -q "instruction limit reached: 100[0-9]* instructions (--max-instructions 100000)" "$tmp/i.err" ||
  fail "--max-instructions message: $(cat "$tmp/i.err")"
[ "$(key "$tmp/i.json" stop)" = '"limit"' ] && [ "$(key "$tmp/i.json" complete)" = false ] ||
  fail "--max-instructions stats: $(cat "$tmp/i.json")"
n=$(key "$tmp/i.json" instructions)
# It stops at the first block boundary at or past the limit (a block has at most 128).
[ "$n" -ge 100000 ] && [ "$n" -lt 100128 ] || fail "stopped after $n instructions"
# Without the model, blocks chain inside the threaded code (docs/emulator.md, "Threaded
# dispatch"); the limit stops the run at the same block boundary, also in the program's hot
# loops (5 M instructions in), where every successor is linked.
for limit in 100000 5000000; do
  "$cli" emu --max-instructions $limit --stats "$tmp/t.json" "$prog" >/dev/null 2>&1
  "$cli" emu --timing off --max-instructions $limit --stats "$tmp/o.json" "$prog" >/dev/null 2>&1
  rc=$?
  [ "$rc" = 124 ] || fail "--timing off --max-instructions $limit: exit $rc, expected 124"
  timed=$(key "$tmp/t.json" instructions) untimed=$(key "$tmp/o.json" instructions)
  [ "$timed" -ge $limit ] && [ "$untimed" = "$timed" ] ||
    fail "--max-instructions $limit: stopped after $untimed instructions without the model, $timed with it"
done

"$cli" emu --max-seconds 0.002 --stats "$tmp/s.json" "$prog" >/dev/null 2>"$tmp/s.err"
rc=$?
[ "$rc" = 124 ] || fail "--max-seconds: exit $rc, expected 124"
grep -q "emulated time limit reached: 0.002[0-9]* s (--max-seconds 0.002)" "$tmp/s.err" ||
  fail "--max-seconds message: $(cat "$tmp/s.err")"
[ "$(key "$tmp/s.json" complete)" = false ] || fail "--max-seconds: stats not incomplete"

for sig in INT TERM; do
  "$cli" emu --stats "$tmp/$sig.json" "$prog" >/dev/null 2>"$tmp/$sig.err" &
  pid=$!
  # Signal once the emulator is surely in its run loop: after 0.6 s of its own CPU time (start-up
  # takes well under that; before it, a background job's SIGINT is ignored and SIGTERM kills).
  tck=$(getconf CLK_TCK)
  for _ in $(seq 600); do
    read -ra st <"/proc/$pid/stat" 2>/dev/null || break
    [ $(( (st[13] + st[14]) * 10 / tck )) -ge 6 ] && break
    sleep 0.05
  done
  kill -s "$sig" "$pid"
  wait "$pid"
  rc=$?
  want=$([ "$sig" = INT ] && echo 130 || echo 143)
  [ "$rc" = "$want" ] || fail "SIG$sig: exit $rc, expected $want ($(cat "$tmp/$sig.err"))"
  grep -q "interrupted by SIG$sig" "$tmp/$sig.err" || fail "SIG$sig message: $(cat "$tmp/$sig.err")"
  [ "$(key "$tmp/$sig.json" stop)" = '"interrupted"' ] &&
    [ "$(key "$tmp/$sig.json" complete)" = false ] || fail "SIG$sig stats: $(cat "$tmp/$sig.json")"
done
echo "limits and signals stop the run with 124 / 130 / 143 and incomplete stats"
