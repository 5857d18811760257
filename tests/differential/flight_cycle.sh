#!/usr/bin/env bash
# The flight planner's PowerPC build under `roverpil emu`: one recorded planning cycle must give
# the same JSON report as the host build and as qemu-ppc (--clock none: no timing fields), and a
# timed run reports its emulated seconds.
#   flight_cycle.sh EMU_CLI PLAN_CLI HOST_FLIGHT_CYCLE PPC_FLIGHT_CYCLE [QEMU_PPC]
set -u
emu=$1 plan=$2 host_fc=$3 ppc_fc=$4 qemu=${5:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$plan" plan --terrain random:cfa=0.07,slope=5,seed=3 --goal 20,5 --record "$tmp/cycle.rec" \
  >/dev/null || { echo "could not record a planning cycle"; exit 1; }
"$host_fc" "$tmp/cycle.rec" --clock none >"$tmp/host.json" || { echo "host flight-cycle failed"; exit 1; }
"$emu" emu "$ppc_fc" "$tmp/cycle.rec" --clock none >"$tmp/emu.json" || { echo "emulated flight-cycle failed"; exit 1; }
if ! cmp -s "$tmp/host.json" "$tmp/emu.json"; then
  echo "host and emulated planning decisions differ:"; diff "$tmp/host.json" "$tmp/emu.json" | head -20
  exit 1
fi
"$emu" emu --stats "$tmp/stats.json" "$ppc_fc" "$tmp/cycle.rec" --clock monotonic >"$tmp/timed.json" || exit 1
if [ -n "$qemu" ]; then
  env -i "$qemu" -cpu 750 "$ppc_fc" "$tmp/cycle.rec" --clock none >"$tmp/qemu.json" ||
    { echo "flight-cycle under qemu-ppc failed"; exit 1; }
  cmp -s "$tmp/qemu.json" "$tmp/emu.json" || { echo "qemu-ppc report differs:"; diff "$tmp/qemu.json" "$tmp/emu.json" | head; exit 1; }
fi
echo "identical reports (host${qemu:+, qemu-ppc}); timed run:"
grep '"phase_seconds"' "$tmp/timed.json"
grep -E '"(instructions|cycles|emulated_seconds|mips|realtime_factor|dcache_misses|branch_mispredicts)"' "$tmp/stats.json"
grep -q '"emulated_seconds": [0-9]' "$tmp/stats.json"
