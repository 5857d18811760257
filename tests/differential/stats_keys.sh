#!/usr/bin/env bash
# --stats writes JSON with every documented key; --timing off still reports instructions.
#   stats_keys.sh CLI PROGRAM
set -u
cli=$1 prog=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for timing in rad750 off; do
  "$cli" emu --timing "$timing" --stats "$tmp/s.json" "$prog" >/dev/null || exit 1
  for key in instructions cycles emulated_seconds host_seconds mips realtime_factor icache_misses \
             dcache_misses branch_mispredicts unimplemented_syscalls; do
    grep -q "\"$key\":" "$tmp/s.json" || { echo "--timing $timing: no key $key"; cat "$tmp/s.json"; exit 1; }
  done
  grep -q '"instructions": [1-9]' "$tmp/s.json" || { echo "no instructions counted"; exit 1; }
done
"$cli" emu --trace "$tmp/t.txt" "$prog" >/dev/null || exit 1
head -3 "$tmp/t.txt"
[ "$(wc -l <"$tmp/t.txt")" -gt 1000 ] || { echo "trace too short"; exit 1; }
echo "stats and trace ok"
