#!/usr/bin/env bash
# cache_flush_interval_cycles (a CPU shared with tasks that evict the caches): the same program
# runs the same instructions with the same output, but misses more and takes longer, and the
# caches were flushed about once per interval.
#   cache_flush.sh CLI PROGRAM FLUSH_PROFILE.json INTERVAL
set -u
cli=$1 prog=$2 profile=$3 interval=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$cli" emu --stats "$tmp/base.json" "$prog" >"$tmp/base.out" || exit 1
"$cli" emu --profile "$profile" --stats "$tmp/flush.json" "$prog" >"$tmp/flush.out" || exit 1
cmp -s "$tmp/base.out" "$tmp/flush.out" || { echo "outputs differ"; exit 1; }
get() { sed -n "s/^ *\"$2\": \([0-9]*\),\$/\1/p" "$tmp/$1.json"; }
for k in instructions cycles dcache_misses icache_misses cache_flushes; do
  echo "$k: $(get base "$k") -> $(get flush "$k")"
done
[ "$(get base instructions)" = "$(get flush instructions)" ] || { echo "instructions differ"; exit 1; }
[ "$(get base cache_flushes)" = 0 ] || { echo "default profile flushed"; exit 1; }
awk -v c0="$(get base cycles)" -v c1="$(get flush cycles)" \
    -v d0="$(get base dcache_misses)" -v d1="$(get flush dcache_misses)" \
    -v i0="$(get base icache_misses)" -v i1="$(get flush icache_misses)" \
    -v f="$(get flush cache_flushes)" -v n="$interval" 'BEGIN {
  expect = c1 / n; ok = c1 > c0 && d1 > d0 && i1 > i0 && f >= expect - 1 && f <= expect + 1;
  if (!ok) print "expected more cycles and misses and about " expect " flushes, got " f;
  exit !ok }'
