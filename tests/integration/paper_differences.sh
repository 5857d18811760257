#!/usr/bin/env bash
# tools/report/paper_differences.py on a hand-made campaign folder whose numbers are worked out
# below: inefficiency both ways, the ACE bins, the slope-cap means (weighted too) and the timeout
# row; a folder without trials.csv is exit 2; --figure writes a PNG.
#   paper_differences.sh SCRIPT WORKDIR
set -euo pipefail
script=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
/usr/bin/python3 - "$work/c" <<'PY'
import json, os, sys
c = sys.argv[1]
os.makedirs(c + "/trials")
json.dump({"goal_m": 80}, open(c + "/campaign.json", "w"))
head = "class,trial,variant,terrain,cfa,slope_deg,weight,exit_code,outcome\n"
rows = [("0", "baseline", 0.10, 10, 0.5, "reached_goal"),
        ("1", "baseline", 0.05, 22, 0.25, "timeout"),
        ("0", "first", 0.10, 10, 0.5, "reached_goal"),
        ("1", "first", 0.05, 22, 0.25, "no_feasible_path"),
        ("2", "baseline", 0.12, 5, 0.4, "not_run")]  # not run: no folder, must be skipped
with open(c + "/trials.csv", "w") as f:
    f.write(head + "".join(f"complex,{i},{v},random,{cfa},{s},{w},0,{o}\n"
                           for i, v, cfa, s, w, o in rows))
cyc_head = "cycle,ace_evaluations,paths_evaluated,outcome,maneuver,turn_deg,x_m\n"
def trial(name, length, reached, success, outcome, stopped, cycles, traj):
    d = f"{c}/trials/{name}"
    os.makedirs(d)
    json.dump({"outcome": outcome, "success": success, "path_length_m": length,
               "straight_line_reached_m": reached, "stopped_time_s": stopped,
               "path_inefficiency": length / reached - 1 if success else None},
              open(d + "/summary.json", "w"))
    with open(d + "/cycles.csv", "w") as f:
        f.write(cyc_head + "".join(f"{k + 1},{a},{p},{o},{m},{t},0\n"
                                   for k, (a, p, o, m, t) in enumerate(cycles)))
    with open(d + "/trajectory.csv", "w") as f:
        f.write("t_s,x_m,y_m,heading_deg\n" + "".join(f"{t},{x},0,{h}\n" for t, x, h in traj))
arc = lambda a, p=10: (a, p, "path_found", "arc", 0)
turn = lambda a, deg: (a, 400, "path_found", "turn", deg)
# 84 m driven at 1 m/s with a 2 m back-up (x 0,1,2,3,2,1,2,...,80): 4 m of it below 5 m chords.
xs = [0, 1, 2, 3, 2, 1] + list(range(2, 81))
trial("complex_0_baseline", 84, 80, True, "reached_goal", 0,
      [arc(250), arc(350), arc(1400, 100), (0, 0, "goal_reached", "none", 0)],
      [(t, x, 0) for t, x in enumerate(xs)])
# Three turns in place, +30, -30, +30 (two reversals), 1 s each; 100 s waiting for plans.
trial("complex_1_baseline", 0, 0, False, "timeout", 100,
      [turn(3000, 30), turn(2000, -30), turn(1000, 30)],
      [(0, 0, 0), (1, 0, 30), (2, 0, 0), (3, 0, 30)])
trial("complex_0_first", 82, 79, True, "reached_goal", 0,
      [arc(24), arc(56), (0, 0, "goal_reached", "none", 0)],
      [(t, x, 0) for t, x in enumerate(range(0, 80))])
trial("complex_1_first", 3, 0, False, "no_feasible_path", 0,
      [arc(500), (700, 1694, "no_feasible_path", "none", 0)], [(0, 0, 0), (3, 3, 0)])
PY
/usr/bin/python3 "$script" "$work/c" --figure "$work/c.png" > "$work/c.md" || fail "exit $?"
/usr/bin/python3 - "$work/c.md" "$work/c.png" <<'PY' || fail "tables"
import sys
md, png = open(sys.argv[1]).read(), open(sys.argv[2], "rb").read()
want = [
    "class complex, 4 trials that ran, 2 terrains, goal 80 m",
    # 84/80 - 1 both ways (it stopped on the goal line); weighted the same (one trial);
    # 4 m of 80 below the chords; 2 m driven backwards; no turn-in-place cycle.
    "| baseline | 1 of 2 | 5.0 % | 5.0 % | 5.0 % / 5.0 % | 5.0 % | 0 / 0 | 5.0 % | 0.0 m | 2.00 m "
    "| 0.0 % |",
    # 82/79 - 1 = 3.8 % to where it stopped, 82/80 - 1 = 2.5 % to the goal.
    "| first | 1 of 2 | 3.8 % | 2.5 % | 3.8 % / 2.5 % |",
    # baseline cycles 250, 350, 1400, 0 | 3000, 2000, 1000: 8000 evaluations in 7 cycles.
    "| baseline | 7 | 1143 | 1000 | 2000 | 2000 | 14.3 / 0.0 % | 14.3 / 3.1 % | 14.3 / 4.4 % | "
    "28.6 / 30.0 % | 28.6 / 62.5 % | 325, 75.0 % |",
    # 6 cycles found a path: 10, 10, 100, 400, 400, 400 paths (p50 = the 3rd); none at the first.
    "| baseline | 6 | 100 / 400 | 0.0 % | 33.3 % | 50.0 % |",
    # weighted: (0.5 * 2000 + 0.25 * 6000) / (0.5 * 4 + 0.25 * 3) = 909
    "| all | 1143 / 909 (2) | 256 / 170 (2) |",
    "| ≤ 15° | 500 / 500 (1) | 27 / 27 (1) |",
    "| 1 | baseline | 5.0 %, 22.0° | 3 | 2000 | 3 | 2 / 2 | 90° | 0.0 m, 0.0 m | 0 / 3 / 100 | "
    "first no_feasible_path |",
]
for w in want:
    assert w in md, f"missing: {w}\n---\n{md}"
assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20000, len(png)
PY
set +e
err=$(/usr/bin/python3 "$script" "$work/nowhere" 2>&1 >/dev/null); rc=$?
set -e
[ $rc -eq 2 ] && grep -q "nowhere/trials.csv" <<<"$err" || fail "no campaign: $rc $err"
echo "paper_differences: 3 checks passed"
