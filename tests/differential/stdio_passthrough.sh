#!/usr/bin/env bash
# stdin in, stdout and stderr out, exit status back, through `roverpil emu`.
#   stdio_passthrough.sh CLI STDIN_ECHO_PROGRAM
set -u
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf 'first line\nsecond\nthird\n' | "$1" emu "$2" >"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" = 3 ] || { echo "exit status $rc, expected 3 (the guest's line count)"; exit 1; }
[ "$(cat "$tmp/out")" = "$(printf 'FIRST LINE\nSECOND\nTHIRD')" ] || { echo "stdout:"; cat "$tmp/out"; exit 1; }
grep -qx "24 bytes" "$tmp/err" || { echo "stderr:"; cat "$tmp/err"; exit 1; }
echo "stdin, stdout, stderr and exit status passed through"
