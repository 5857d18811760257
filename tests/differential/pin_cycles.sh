#!/usr/bin/env bash
# The cycle-count pin (docs/timing-model.md, "Pinned cycle counts"): every program in LIST is run
# under `roverpil emu` with the RAD750 model and must give the instructions, cycles, cache misses,
# mispredicts and exit status recorded in PINS, to the cycle. A speed change to the emulator or
# the model that alters any of them fails here.
#   pin_cycles.sh check|record CLI LIST PINS GUEST_DIR PINNED_DIR
# LIST: one program a line, "NAME PROFILE PROGRAM [ARGS...]" with @GUEST@ and @PINNED@ standing
# for the two folders. Each program runs as /pin/NAME (--guest-path) with an empty environment
# and stdin from /dev/null, so the worktree's location does not enter the counts. The program's
# sha256 is pinned too: a rebuilt program with other bytes is reported as such (re-record with
# `record` and say why in the commit), not as a timing change. Arguments ending in .gz are
# decompressed into a temporary folder first (the committed flight build and its record).
set -u
mode=$1 cli=$2 list=$3 pins=$4 guest=$5 pinned=$6
tmp=$(mktemp -d /tmp/rp-pin.XXXXXXXX)  # a fixed-length path: it is in the flight's argv
trap 'rm -rf "$tmp"' EXIT
[ "$mode" = check ] || [ "$mode" = record ] || { echo "mode: check or record"; exit 2; }

field() { sed -n "s/^ *\"$2\": \([0-9]*\),\{0,1\}$/\1/p" "$1"; }

measure() {  # NAME PROFILE PROGRAM ARGS... -> one pin line on stdout
  local name=$1 profile=$2 prog=$3
  shift 3
  "$cli" emu --profile "$profile" --guest-path "/pin/$name" --stats "$tmp/s.json" "$prog" "$@" \
    </dev/null >/dev/null 2>"$tmp/err"
  local rc=$?
  [ -s "$tmp/s.json" ] || { echo "$name: no stats written (exit $rc): $(head -c 300 "$tmp/err")" >&2; return 1; }
  local sum
  sum=$(sha256sum "$prog" | cut -c1-16)
  echo "$name $sum exit=$rc insns=$(field "$tmp/s.json" instructions) cycles=$(field "$tmp/s.json" cycles)" \
    "imiss=$(field "$tmp/s.json" icache_misses) dmiss=$(field "$tmp/s.json" dcache_misses)" \
    "l2miss=$(field "$tmp/s.json" l2_misses) branches=$(field "$tmp/s.json" branches)" \
    "mispredicts=$(field "$tmp/s.json" branch_mispredicts) flushes=$(field "$tmp/s.json" cache_flushes)"
}

: >"$tmp/now"
while read -r line; do
  case "$line" in '' | '#'*) continue ;; esac
  line=${line//@GUEST@/$guest}
  line=${line//@PINNED@/$pinned}
  args=()
  for word in $line; do
    if [[ $word == *.gz ]]; then
      plain="$tmp/$(basename "${word%.gz}")"
      [ -f "$plain" ] || gzip -dc "$word" >"$plain" || { echo "cannot decompress $word"; exit 3; }
      chmod +x "$plain"
      word=$plain
    fi
    args+=("$word")
  done
  measure "${args[@]}" >>"$tmp/now" || exit 3
done <"$list"

if [ "$mode" = record ]; then
  cp "$tmp/now" "$pins"
  echo "recorded $(wc -l <"$pins") pins in $pins"
  exit 0
fi
status=0
while read -r name sum rest; do
  want=$(grep "^$name " "$pins") || { echo "$name: not pinned (record it)"; status=1; continue; }
  read -r _ want_sum want_rest <<<"$want"
  if [ "$sum" != "$want_sum" ]; then
    echo "$name: the program itself changed (sha256 $sum, pinned $want_sum): re-record, saying why"
    status=1
  elif [ "$rest" != "$want_rest" ]; then
    echo "$name: counts changed"
    echo "  pinned: $want_rest"
    echo "  now:    $rest"
    status=1
  fi
done <"$tmp/now"
[ "$status" = 0 ] && echo "all $(wc -l <"$tmp/now") pinned programs give their pinned counts"
exit $status
