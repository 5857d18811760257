#!/usr/bin/env bash
# Timing budgets under the emulator, on a short flat drive: per-phase cycles and instructions from
# the emulator's counters agree with the phase times; a slower --clock-hz changes the seconds and
# not the cycles; and `roverpil budget --sweep` brackets the minimum clock and CPU share where the
# clock-invariant cycle counts put them.
#   budget_emulated.sh CLI WORKDIR
set -euo pipefail
cli=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
# scenario NAME PLANNING_MAX: a 3 m drive on flat ground, emulated, with per-phase budgets.
scenario() {
  cat > "$work/$1.yaml" <<YAML
version: 1
name: $1
seed: 5
flight: emulated
terrain: flat
sequence:
  - autonav_to: {x: 3, y: 0}
expect:
  outcome: reached_goal
  budgets:
    map: {p95_s: 5}
    ace: {max_s: 20}
    planning: {max_s: $2}
YAML
}
scenario flat 60
"$cli" run "$work/flat.yaml" --out "$work/f200" --quiet >/dev/null || fail "emulated run exited $?"
"$cli" run "$work/flat.yaml" --out "$work/f100" --quiet --clock-hz 100e6 >/dev/null ||
  fail "100 MHz run exited $?"
python3 - "$work/f200" "$work/f100" <<'PY' || fail "phase counters"
import csv, json, sys
phases = ["map", "terrain_analysis", "ranking", "ace"]
a = list(csv.DictReader(open(sys.argv[1] + "/cycles.csv")))
b = list(csv.DictReader(open(sys.argv[2] + "/cycles.csv")))
assert a and len(a) == len(b), (len(a), len(b))
assert json.load(open(sys.argv[2] + "/summary.json"))["emulator"]["clock_hz"] == 100e6
for r, s in zip(a, b):
    # The cycle that finds the goal reached stops after terrain analysis: no ranking, no ACE.
    for p in phases if r["outcome"] == "path_found" else phases[:2]:
        cyc, ins, sec = int(r[p + "_cycles"]), int(r[p + "_instructions"]), float(r[p + "_s"])
        assert cyc > 0 and 0 < ins <= 2 * cyc, (r["cycle"], p, cyc, ins)  # 2-wide dispatch
        # The same boundaries on the emulated clock, give or take the clock and counter reads.
        assert abs(cyc / 200e6 - sec) < 2e-5, (r["cycle"], p, cyc, sec)
        # Half the clock: the same cycles and instructions, twice the seconds.
        assert (s[p + "_cycles"], s[p + "_instructions"]) == (r[p + "_cycles"], r[p + "_instructions"]), p
        assert abs(float(s[p + "_s"]) - 2 * sec) < 2e-5, (p, s[p + "_s"], sec)
    for k in ("maneuver", "turn_deg", "curvature_1pm", "length_m"):
        assert r[k] == s[k], ("decision differs", r["cycle"], k)
PY

# The sweep: a planning limit 1.5 times the 200 MHz maximum must fail below 200/1.5 MHz and at a
# share below 1/1.5, since the cycle counts do not change with the clock or the share.
limit=$(python3 -c "import json,sys; print(1.5 * json.load(open(sys.argv[1]))['planning_time_s']['max'])" "$work/f200/summary.json")
scenario sweep "$limit"
"$cli" budget --sweep "$work/sweep.yaml" --clock-mhz 100:200 --clock-step-mhz 40 --share 0.1:1 \
  --share-step 0.4 --out "$work/sw" > "$work/sweep.txt" 2>/dev/null || { cat "$work/sweep.txt"; fail "sweep exited $?"; }
python3 - "$work/sw/sweep.json" <<'PY' || { cat "$work/sweep.txt"; fail "sweep result"; }
import json, sys
j = json.load(open(sys.argv[1]))
assert j["decisions_identical"] and j["poses_identical"] and j["counts_identical"], j
runs = j["runs"]
for axis, edge, step in (("clock", 200e6 / 1.5, 40e6), ("share", 1 / 1.5, 0.4)):
    mine = [r for r in runs if r["axis"] in (axis, "reference")]
    value = lambda r: r["value"] if r["axis"] == axis else (200e6 if axis == "clock" else 1.0)
    passed = min(value(r) for r in mine if r["met"])
    failed = max(value(r) for r in mine if not r["met"] and value(r) < passed)
    assert failed < edge <= passed and passed - failed <= step + 1e-9, (axis, failed, edge, passed)
    assert all(r["met"] == (value(r) >= edge) for r in mine), (axis, mine)
    assert all(r["counts_identical"] for r in runs), "cycle counts changed with the timing"
PY
grep -q 'decisions identical, poses identical, emulator counts identical across .*: only time changed' \
  "$work/sweep.txt" || fail "sweep does not say the decisions, poses and counts stayed"
echo "budget_emulated: all checks passed"
