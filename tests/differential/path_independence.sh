#!/usr/bin/env bash
# Results do not depend on where they are written, nor on the host's load: one emulated scenario
# run into two folders whose paths differ in length (.../run_emu and .../run_emu2), the second
# with every CPU kept busy, must give byte-identical summary.json and cycles.csv.
#   path_independence.sh CLI SCENARIO WORKDIR
set -u
cli=$1 scenario=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

"$cli" run "$scenario" --out "$work/run_emu" --quiet >/dev/null || fail "first run exited $?"

# Saturate the CPUs for the second run (ended by their pids, below and on exit).
busy=()
for _ in $(seq "$(nproc)"); do
  (while :; do :; done) &
  busy+=($!)
done
stop_busy() { for p in "${busy[@]}"; do kill "$p" 2>/dev/null; done; }
trap stop_busy EXIT
"$cli" run "$scenario" --out "$work/run_emu2" --quiet >/dev/null || fail "second run exited $?"
stop_busy

for f in summary.json cycles.csv; do
  cmp -s "$work/run_emu/$f" "$work/run_emu2/$f" || {
    diff "$work/run_emu/$f" "$work/run_emu2/$f" | head -20
    fail "$f differs between run_emu and run_emu2 (the second under load)"
  }
done
grep -q '"flight_mode": "emulated"' "$work/run_emu/summary.json" || fail "not an emulated run"
echo "identical summary.json and cycles.csv from run_emu and run_emu2 (under load):"
grep -E '"(instructions|cycles)"' "$work/run_emu/summary.json"
