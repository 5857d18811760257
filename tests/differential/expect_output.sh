#!/usr/bin/env bash
# PROGRAM's stdout under `roverpil emu` must equal EXPECTED_FILE and it must exit 0.
#   expect_output.sh CLI EXPECTED_FILE PROGRAM [ARGS...]
set -u
cli=$1 expected=$2
shift 2
out=$("$cli" emu "$@") || { echo "exit status $?"; exit 1; }
if ! diff <(printf '%s\n' "$out") "$expected"; then echo "(< roverpil emu, > expected)"; exit 1; fi
echo "as expected: $(wc -l <"$expected") lines"
