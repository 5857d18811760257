#!/usr/bin/env bash
# The processor-in-the-loop run: ground + flight-nav (PowerPC) under the RAD750 emulator, over DDS.
#   run_emulated.sh CLI SCENARIO WORKDIR
set -euo pipefail
cli=$1 scenario=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
field() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(d[sys.argv[2]])" "$1" "$2"; }

# 1. Emulated flight reaches the goal; planning time is emulated time; the emulator's counts are in.
"$cli" run "$scenario" --flight emulated --out "$work/e1" --quiet --domain 221 >/dev/null || fail "emulated run exited $?"
[ "$(field "$work/e1/summary.json" outcome)" = reached_goal ] || fail "outcome $(field "$work/e1/summary.json" outcome)"
python3 - "$work/e1/summary.json" <<'PY' || fail "summary: emulated clock or emulator counts missing"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["planning_time_s"]["clock"] == "emulated"
assert d["emulator"]["instructions"] > 10**8 and d["emulator"]["cycles"] > 10**8
assert 0 < d["planning_time_s"]["p50"] < d["planning_time_s"]["max"]
assert d["phase_time_s"]["ace"] > 0 and d["phase_time_s"]["map"] > 0
PY
[ -s "$work/e1/performance.json" ] || fail "no performance.json"

# 2. Determinism: a second emulated run is byte-identical (emulated time does not depend on the host).
"$cli" run "$scenario" --flight emulated --out "$work/e2" --quiet --domain 222 >/dev/null || fail "second emulated run exited $?"
cmp "$work/e1/summary.json" "$work/e2/summary.json" || fail "summary.json differs between emulated runs"
cmp "$work/e1/cycles.csv" "$work/e2/cycles.csv" || fail "cycles.csv differs between emulated runs"

# 3. Native and emulated flight choose the same maneuvers, with the same ACE counts, cycle by cycle.
"$cli" run "$scenario" --flight native --out "$work/n" --quiet --domain 223 >/dev/null || fail "native run exited $?"
cut -d, -f1,10-21 "$work/n/cycles.csv" > "$work/native_decisions.csv"
cut -d, -f1,10-21 "$work/e1/cycles.csv" > "$work/emulated_decisions.csv"
cmp "$work/native_decisions.csv" "$work/emulated_decisions.csv" || fail "native and emulated flights decided differently"
echo "run_emulated: 3 checks passed ($(($(wc -l < "$work/n/cycles.csv") - 1)) cycles)"
