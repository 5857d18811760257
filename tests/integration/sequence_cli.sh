#!/usr/bin/env bash
# Operator zones, `set` steps and the pose estimate end to end (native flight over DDS):
#   sequence_cli.sh CLI SOURCE_DIR WORKDIR
set -euo pipefail
cli=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
field() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"; }

# 1. The keep-out detour reaches its goal around the zone: no trajectory sample inside the zone
#    (checked here from trajectory.csv, independently of the ground's own check), and a path
#    longer than the straight line.
"$cli" run "$src/scenarios/keep_out_detour.yaml" --out "$work/detour" --quiet >/dev/null ||
  fail "detour run exited $?"
[ "$(field "$work/detour/summary.json" outcome)" = reached_goal ] || fail "detour outcome"
python3 - "$work/detour" <<'PY' || fail "detour trajectory"
import csv, json, sys
d = sys.argv[1]
rows = [(float(r["x_m"]), float(r["y_m"])) for r in csv.DictReader(open(d + "/trajectory.csv"))]
inside = [p for p in rows if 8 < p[0] < 12 and -4 < p[1] < 4]
s = json.load(open(d + "/summary.json"))
assert not inside, f"{len(inside)} samples inside the keep-out zone, first {inside[0]}"
assert any(8 < x < 12 for x, _ in rows), "the rover never passed the zone"
assert s["path_length_m"] > s["straight_line_m"] + 2, "no detour"
PY

# 2. A blind drive into a keep-out zone is a safety violation naming the zone's step and line.
cat > "$work/into_zone.yaml" <<'YAML'
version: 1
terrain: flat
sequence:
  - keep_out: [[3, -1], [5, -1], [5, 1], [3, 1]]
  - straight: 6
expect: {outcome: reached_goal}
YAML
set +e
"$cli" run "$work/into_zone.yaml" --out "$work/into" --quiet >/dev/null; rc=$?
set -e
[ $rc -eq 1 ] || fail "into keep-out: exit $rc (expected 1, expectations failed)"
[ "$(field "$work/into/summary.json" outcome)" = safety_violation ] || fail "into keep-out: outcome"
field "$work/into/summary.json" detail | grep -q "entered the keep-out zone of step 1 (line 4) at (3.0" ||
  fail "into keep-out: detail $(field "$work/into/summary.json" detail)"

# 3. Leaving a keep-in zone likewise.
cat > "$work/leave.yaml" <<'YAML'
version: 1
terrain: flat
sequence:
  - keep_in: [[-2, -2], [4, -2], [4, 2], [-2, 2]]
  - arc: {curvature: 0.2, length: 6}
YAML
"$cli" run "$work/leave.yaml" --out "$work/leave" --quiet >/dev/null || fail "keep-in run exited $?"
[ "$(field "$work/leave/summary.json" outcome)" = safety_violation ] || fail "keep-in: outcome"
field "$work/leave/summary.json" detail | grep -q "left the keep-in zone" || fail "keep-in: detail"

# 3b. A start the referee rejects (35 deg of tilt, over the 30 deg limit) ends the run there as a
#     safety violation at the start pose, not as whatever the flight made of it.
cat > "$work/steep.yaml" <<'YAML'
version: 1
terrain: "plane:35"
sequence:
  - autonav_to: {x: 5, y: 0}
YAML
"$cli" run "$work/steep.yaml" --out "$work/steep" --quiet >/dev/null || fail "steep start exited $?"
[ "$(field "$work/steep/summary.json" outcome)" = safety_violation ] ||
  fail "steep start: outcome $(field "$work/steep/summary.json" outcome)"
field "$work/steep/summary.json" detail | grep -q "^at the start pose: tilt 35.00 deg" ||
  fail "steep start: detail $(field "$work/steep/summary.json" detail)"
[ "$(field "$work/steep/summary.json" cycles)" = 0 ] || fail "steep start: the flight planned"

# 4. `set` steps reach the flight and the ground between segments: after `first_feasible: true`
#    every cycle stops at its first feasible path (before it, the 250-evaluation stop rule goes on
#    past it), and the new stereo latency is used.
cat > "$work/set.yaml" <<'YAML'
version: 1
terrain: flat
sequence:
  - autonav_to: {x: 5, y: 0}
  - set: {planner: {first_feasible: true}, timing: {stereo_latency_s: 4}}
  - autonav_to: {x: 10, y: 0}
YAML
"$cli" run "$work/set.yaml" --out "$work/set" --quiet >/dev/null || fail "set run exited $?"
python3 - "$work/set/cycles.csv" <<'PY' || fail "set steps"
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["outcome"] == "path_found"]
before = [r for r in rows if r["step"] == "1"]
after = [r for r in rows if r["step"] == "3"]
assert before and after, "both segments plan"
assert all(int(r["ace_evaluations"]) >= 250 for r in before), "stop rule M=250 before the set"
assert any(int(r["paths_feasible"]) > 1 for r in before), "M=250 validates several paths"
assert all(int(r["paths_feasible"]) == 1 for r in after), "first feasible after the set"
lat = {round(float(r["t_ready_s"]) - float(r["t_capture_s"]), 9) for r in after}
assert lat == {4.0}, f"stereo latency after the set: {lat}"
PY
# 5. The flight is told the visual-odometry estimate, which drifts from the truth by about 1 % of
#    the distance driven; with `pose_estimate: perfect` it is told the truth.
python3 - "$work/set" <<'PY' || fail "pose estimate drift"
import csv, json, math, sys
d = sys.argv[1]
s = json.load(open(d + "/summary.json"))["pose_estimate"]
assert s["model"] == "visual_odometry", s
assert 0 < s["final_error_m"] < 0.05 * s["distance_m"], s
rows = list(csv.DictReader(open(d + "/cycles.csv")))
gap = max(math.hypot(float(r["x_m"]) - float(r["estimate_x_m"]), float(r["y_m"]) - float(r["estimate_y_m"])) for r in rows)
assert gap > 0.001, f"the estimate never left the truth ({gap} m)"
PY
sed 's/^terrain: flat$/terrain: flat\npose_estimate: perfect/' "$work/set.yaml" > "$work/perfect.yaml"
"$cli" run "$work/perfect.yaml" --out "$work/perfect" --quiet >/dev/null || fail "perfect run exited $?"
python3 - "$work/perfect" <<'PY' || fail "perfect pose estimate"
import csv, json, sys
d = sys.argv[1]
assert json.load(open(d + "/summary.json"))["pose_estimate"]["max_error_m"] == 0
for r in csv.DictReader(open(d + "/cycles.csv")):
    assert (r["x_m"], r["y_m"]) == (r["estimate_x_m"], r["estimate_y_m"]), r["cycle"]
PY
# 6. A leg's distance budget: a 10 m leg allowed 3 m ends as distance_limit after about 3 m.
cat > "$work/budget.yaml" <<'YAML'
version: 1
terrain: flat
sequence:
  - autonav_to: {x: 10, y: 0, max_distance_m: 3}
YAML
"$cli" run "$work/budget.yaml" --out "$work/budget" --quiet >/dev/null || fail "budget run exited $?"
[ "$(field "$work/budget/summary.json" outcome)" = distance_limit ] || fail "budget: outcome"
python3 - "$work/budget/summary.json" <<'PY' || fail "budget: distance"
import json, sys
s = json.load(open(sys.argv[1]))
assert 3 < s["path_length_m"] <= 4, s["path_length_m"]
assert "step 1 (line 4)" in s["detail"], s["detail"]
PY
echo "sequence_cli: 6 checks passed"
