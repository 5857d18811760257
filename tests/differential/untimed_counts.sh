#!/usr/bin/env bash
# Without the model, blocks chain inside the threaded code and count their own instructions
# (docs/emulator.md, "Threaded dispatch"). Each program must retire the same instructions with
# the same exit status as with the model, which counts in the run loop: through faults, code
# flushes, longjmp and exceptions.
#   untimed_counts.sh CLI PROGRAM...
set -u
cli=$1
shift
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
count() { sed -n 's/^ *"instructions": \([0-9]*\),\{0,1\}$/\1/p' "$1"; }
status=0
for prog in "$@"; do
  "$cli" emu --stats "$tmp/t.json" "$prog" </dev/null >/dev/null 2>&1
  timed_rc=$?
  "$cli" emu --timing off --stats "$tmp/u.json" "$prog" </dev/null >/dev/null 2>&1
  untimed_rc=$?
  timed=$(count "$tmp/t.json") untimed=$(count "$tmp/u.json")
  if [ -z "$timed" ] || [ "$timed" != "$untimed" ] || [ "$timed_rc" != "$untimed_rc" ]; then
    echo "FAIL: $(basename "$prog"): $timed instructions (exit $timed_rc) with the model," \
      "$untimed (exit $untimed_rc) without"
    status=1
  else
    echo "$(basename "$prog"): $timed instructions, exit $timed_rc, either way"
  fi
done
exit $status
