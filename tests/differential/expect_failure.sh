#!/usr/bin/env bash
# A bad-input or infrastructure case: the command must exit with EXPECTED_RC and its stderr must
# contain every given fragment.
#   expect_failure.sh EXPECTED_RC "FRAGMENT1|FRAGMENT2|..." COMMAND [ARGS...]
set -u
expected=$1 fragments=$2
shift 2
err=$("$@" 2>&1 >/dev/null)
rc=$?
echo "exit $rc; stderr: $err"
[ "$rc" = "$expected" ] || { echo "expected exit $expected"; exit 1; }
IFS='|' read -ra parts <<<"$fragments"
for f in "${parts[@]}"; do
  grep -qF -- "$f" <<<"$err" || { echo "stderr lacks '$f'"; exit 1; }
done
