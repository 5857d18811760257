#!/usr/bin/env bash
# Differential test: PROGRAM's stdout and exit status under `roverpil emu` must equal those under
# the reference, byte for byte.
#   compare.sh CLI qemu QEMU_PPC PROGRAM [ARGS...]   reference: qemu-ppc -cpu 750 PROGRAM
#   compare.sh CLI host HOST_EXE PROGRAM [ARGS...]   reference: the same source built for the host
# RP_EMU_FLAGS (optional) goes to `roverpil emu` before PROGRAM, e.g. "--timing off".
set -u
cli=$1 kind=$2 ref=$3 prog=$4
shift 4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# shellcheck disable=SC2086  # RP_EMU_FLAGS is a list of flags
"$cli" emu ${RP_EMU_FLAGS:-} "$prog" "$@" >"$tmp/emu.out" 2>"$tmp/emu.err"
emu_rc=$?
# The references run with an empty environment, as `roverpil emu` gives its guest one: glibc's
# start-up reads the environment, so the two runs would otherwise execute different code.
case "$kind" in
  qemu) env -i "$ref" -cpu 750 "$prog" "$@" >"$tmp/ref.out" 2>"$tmp/ref.err" ;;
  host) env -i "$ref" "$@" >"$tmp/ref.out" 2>"$tmp/ref.err" ;;
  *) echo "compare.sh: unknown reference kind $kind" >&2; exit 2 ;;
esac
ref_rc=$?
status=0
if [ "$emu_rc" != "$ref_rc" ]; then
  echo "exit status differs: roverpil emu $emu_rc, $kind reference $ref_rc"
  status=1
fi
if ! cmp -s "$tmp/emu.out" "$tmp/ref.out"; then
  echo "stdout differs (< roverpil emu, > $kind reference):"
  diff "$tmp/emu.out" "$tmp/ref.out" | head -40
  status=1
fi
if [ $status -ne 0 ]; then
  echo "--- roverpil emu stderr:"; head -20 "$tmp/emu.err"
else
  echo "identical: $(wc -l <"$tmp/emu.out") lines, exit status $emu_rc ($kind reference)"
fi
exit $status
