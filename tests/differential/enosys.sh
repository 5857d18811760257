#!/usr/bin/env bash
# An unknown system call answers ENOSYS to the guest and is counted in --stats.
#   enosys.sh CLI CLOCK_ENOSYS_PROGRAM
set -u
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
out=$("$1" emu --stats "$tmp/s.json" "$2") || exit 1
echo "$out"
grep -q "errno 38 (ENOSYS 1)" <<<"$out" || { echo "guest did not see ENOSYS"; exit 1; }
grep -q '"unimplemented_syscalls": 1,' "$tmp/s.json" || { echo "not counted:"; cat "$tmp/s.json"; exit 1; }
grep -q '"4000": 1' "$tmp/s.json" || { echo "number not recorded"; exit 1; }
