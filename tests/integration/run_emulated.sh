#!/usr/bin/env bash
# The processor-in-the-loop run: ground + flight-nav (PowerPC) under the RAD750 emulator, over DDS.
#   run_emulated.sh CLI SCENARIO WORKDIR HARNESS HOST_FLIGHT_NAV
set -euo pipefail
cli=$1 scenario=$2 work=$3 harness=$4 host_nav=$5
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
field() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(d[sys.argv[2]])" "$1" "$2"; }

# 1. Emulated flight reaches the goal; planning time is emulated time; the emulator's counts are in.
"$cli" run "$scenario" --flight emulated --out "$work/e1" --quiet --record-frames "$work/frames.rpms" >/dev/null \
  || fail "emulated run exited $?"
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
"$cli" run "$scenario" --flight emulated --out "$work/e2" --quiet >/dev/null || fail "second emulated run exited $?"
cmp "$work/e1/summary.json" "$work/e2/summary.json" || fail "summary.json differs between emulated runs"
cmp "$work/e1/cycles.csv" "$work/e2/cycles.csv" || fail "cycles.csv differs between emulated runs"

# 3. The native (host) flight, fed the very frames the emulated flight saw, decides the same:
#    maneuver, ACE evaluations and paths ranked, cycle by cycle. (Closed-loop runs of the two modes
#    part ways once their planning times differ: a rover that stops drives on with other slip.)
"$harness" --replay "$work/frames.rpms" "$work/e1/flight_params.rpcy" "$work" -- "$host_nav" > "$work/native_replay.txt" \
  || fail "native replay exited $?"
python3 - "$work/native_replay.txt" "$work/e1/cycles.csv" <<'PY' || fail "native and emulated flights decided differently"
import csv, math, sys
native = [l.split() for l in open(sys.argv[1])]
emulated = list(csv.DictReader(open(sys.argv[2])))
assert len(native) == len(emulated) and native, (len(native), len(emulated))
kinds = {"0": "none", "1": "turn", "2": "arc"}
outcomes = {"0": "path_found", "1": "no_feasible_path", "2": "goal_reached"}
for n, e in zip(native, emulated):
    f = dict(zip(n[0::2], n[1::2]))
    assert f["cycle"] == e["cycle"] and outcomes[f["outcome"]] == e["outcome"] and kinds[f["kind"]] == e["maneuver"], (n, e)
    assert int(f["ace"]) == int(e["ace_evaluations"]) and int(f["ranked"]) == int(e["paths_ranked"]), (n, e)
    assert math.isclose(float.fromhex(f["turn"]), math.radians(float(e["turn_deg"])), rel_tol=1e-12, abs_tol=1e-15), (n, e)
    assert math.isclose(float.fromhex(f["curvature"]), float(e["curvature_1pm"]), rel_tol=1e-12, abs_tol=1e-15), (n, e)
    assert math.isclose(float.fromhex(f["length"]), float(e["length_m"]), rel_tol=1e-12, abs_tol=1e-15), (n, e)
PY
echo "run_emulated: 3 checks passed ($(wc -l < "$work/native_replay.txt") cycles)"
