#!/usr/bin/env bash
# Determinism: the same program run twice gives identical instruction and cycle counts and output.
#   same_cycles.sh CLI PROGRAM [ARGS...]
set -u
cli=$1
shift
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for i in 1 2; do "$cli" emu --stats "$tmp/$i.json" "$@" >"$tmp/$i.out" || exit 1; done
counts() { grep -E '"(instructions|cycles|icache_misses|dcache_misses|branch_mispredicts)"' "$1"; }
if [ "$(counts "$tmp/1.json")" != "$(counts "$tmp/2.json")" ] || ! cmp -s "$tmp/1.out" "$tmp/2.out"; then
  echo "runs differ:"; diff <(counts "$tmp/1.json") <(counts "$tmp/2.json"); exit 1
fi
echo "identical:"; counts "$tmp/1.json"
