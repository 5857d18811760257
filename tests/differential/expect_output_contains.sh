#!/usr/bin/env bash
# A command that must exit 0 with every given fragment in its stdout.
#   expect_output_contains.sh "FRAGMENT1|FRAGMENT2|..." COMMAND [ARGS...]
set -u
fragments=$1
shift
out=$("$@")
rc=$?
[ "$rc" = 0 ] || { echo "exit $rc, expected 0"; exit 1; }
IFS='|' read -ra parts <<<"$fragments"
for f in "${parts[@]}"; do
  grep -qF -- "$f" <<<"$out" || { echo "stdout lacks '$f':"; echo "$out"; exit 1; }
done
echo "ok: $(wc -l <<<"$out") lines"
