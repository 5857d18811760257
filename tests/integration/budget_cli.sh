#!/usr/bin/env bash
# Timing budgets end to end with the native flight (its ACE-count clock, allowed by the scenario):
# a deliberately tight ACE budget fails with exit 1 naming phase, value, limit and cycle; budgets
# the native clock cannot measure are bad input (exit 2) before anything runs; `roverpil budget`
# re-checks stored runs (report, figures, --expect) and the suite's JUnit carries time and the
# budgets as properties.
#   budget_cli.sh CLI WORKDIR
set -euo pipefail
cli=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
# scenario NAME BUDGETS...: a 6 m drive on flat ground with these lines under expect.budgets.
scenario() {
  local name=$1; shift
  { printf 'version: 1\nname: %s\nseed: 3\nterrain: flat\nsequence:\n  - autonav_to: {x: 6, y: 0}\n' "$name"
    printf 'expect:\n  outcome: reached_goal\n  budgets:\n'
    for line in "$@"; do printf '    %s\n' "$line"; done; } > "$work/$name.yaml"
}
scenario tight "allow_ace_count_clock: true" "ace: {p95_s: 1.0}" "planning: {p95_s: 60, max_s: 60}"
scenario loose "allow_ace_count_clock: true" "ace: {p95_s: 10, max_s: 10}" "slack: {min_s: -60}"
scenario unallowed "ace: {p95_s: 1.0}"
scenario phase "allow_ace_count_clock: true" "map: {p95_s: 1.0}"

# 1. The tight budget: exit 1, and the message names the phase, value, limit and cycle.
set +e
"$cli" run "$work/tight.yaml" --out "$work/tight" --quiet > "$work/tight.txt" 2>&1
rc=$?
set -e
[ $rc -eq 1 ] || { cat "$work/tight.txt"; fail "tight budget: exit $rc, expected 1"; }
grep -Eq 'budget ace p95: [0-9.]+ s at cycle [0-9]+ is over its limit 1 s by [0-9.]+ s' "$work/tight.txt" ||
  { cat "$work/tight.txt"; fail "tight budget: message"; }
python3 - "$work/tight" <<'PY' || fail "summary.json budgets"
import csv, json, sys
d = sys.argv[1]
j = json.load(open(d + "/summary.json"))
b = {x["budget"]: x for x in j["budgets"]["checked"]}
assert j["budgets"]["clock"] == "ace_count_model", j["budgets"]
ace = b["ace p95"]
assert not ace["met"] and ace["value"] > 1 and abs(ace["margin"] - (1 - ace["value"])) < 1e-12, ace
# The ACE-count clock's ACE phase: evaluations x 15 ms, at the cycle the budget names.
rows = {int(r["cycle"]): r for r in csv.DictReader(open(d + "/cycles.csv"))}
named = rows[ace["cycle"]]
assert abs(int(named["ace_evaluations"]) * 0.015 - ace["value"]) < 0.015 + 1e-9, (named, ace)
assert b["planning p95"]["met"] and b["planning max"]["met"], b
assert float(named["nav_cpu_share"]) == 1.0
assert all(r["ace_cycles"] == "0" for r in rows.values()), "native runs have no counters"
PY

# 2. Budgets the clock cannot measure: exit 2 with file, line and key, and no run.
for case in "unallowed:needs emulated time" "phase:needs emulated time: the ACE-count clock has no map phase"; do
  name=${case%%:*} why=${case#*:}
  set +e
  "$cli" run "$work/$name.yaml" --out "$work/$name" --quiet > "$work/$name.txt" 2>&1
  rc=$?
  set -e
  [ $rc -eq 2 ] || fail "$name: exit $rc, expected 2"
  grep -Eq "$name.yaml:1[01]: key 'expect.budgets.(ace|map).p95_s': $why" "$work/$name.txt" ||
    { cat "$work/$name.txt"; fail "$name: message"; }
  [ ! -e "$work/$name/summary.json" ] || fail "$name: a refused run left a summary"
done

# 3. roverpil budget re-checks the stored run: the same verdict, a report and its figure.
set +e
"$cli" budget "$work/tight" --out "$work/report" > "$work/budget.txt" 2>&1
rc=$?
set -e
[ $rc -eq 1 ] || { cat "$work/budget.txt"; fail "budget re-check: exit $rc, expected 1"; }
grep -q '| ace p95 | ≤ 1 s |' "$work/report/budget.md" || fail "budget.md: ace p95 row"
grep -q 'FAILED' "$work/report/budget.md" || fail "budget.md: verdict"
[ -s "$work/report/tight_timing.png" ] || fail "no figure"
#    ... against the looser expectations of another file: met, without rerunning.
sed 's/^name: loose/name: tight/' "$work/loose.yaml" > "$work/loose_as_tight.yaml"
"$cli" budget "$work/tight" --expect "$work/loose_as_tight.yaml" --out "$work/report2" >/dev/null ||
  fail "budget --expect: looser limits should be met"
grep -q '| slack min | ≥ -60 s |' "$work/report2/budget.md" || fail "budget.md: --expect limits"
#    ... and a changed cycles.csv no longer repeats the stored verdict.
cp -r "$work/tight" "$work/edited"
python3 - "$work/edited/cycles.csv" <<'PY'
import sys
p = sys.argv[1]
lines = open(p).read().splitlines()
h = lines[0].split(",")
i = h.index("ace_evaluations")
out = [lines[0]]
for l in lines[1:]:
    c = l.split(",")
    c[i] = "1"
    out.append(",".join(c))
open(p, "w").write("\n".join(out) + "\n")
PY
set +e
"$cli" budget "$work/edited" --out "$work/report3" > "$work/edited.txt" 2>&1
rc=$?
set -e
[ $rc -eq 1 ] && grep -q 'disagrees with the stored verdict' "$work/edited.txt" ||
  { cat "$work/edited.txt"; fail "edited cycles.csv: exit $rc"; }

# 4. A suite: JUnit test cases with time (the run's modelled seconds) and budget properties,
#    the failure naming budget, value, limit and cycle; the worst case across the suite.
printf 'version: 1\nname: budgets\nscenarios:\n  - tight.yaml\n  - loose.yaml\n' > "$work/suite.yaml"
set +e
"$cli" suite "$work/suite.yaml" --out "$work/suite" --junit "$work/junit.xml" > /dev/null 2>&1
rc=$?
set -e
[ $rc -eq 1 ] || fail "suite: exit $rc, expected 1"
python3 - "$work/junit.xml" "$work/suite" <<'PY' || fail "junit"
import json, sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
cases = {c.get("name"): c for c in root.iter("testcase")}
for name, c in cases.items():
    s = json.load(open(f"{sys.argv[2]}/{name}/summary.json"))
    assert s["elapsed_s"] > 0 and abs(float(c.get("time")) - s["elapsed_s"]) < 0.01, (name, c.get("time"))
    props = {p.get("name"): p.get("value") for p in c.iter("property")}
    assert props["budget.clock"] == "ace_count_model", props
    assert props["budget.ace.p95_s.limit"] in ("1", "10"), props
    for what in ("value", "margin", "cycle", "met"):
        assert "budget.ace.p95_s." + what in props, (what, props)
f = cases["tight"].find("failure")
assert f is not None and "budget ace p95:" in f.get("message") and "at cycle" in f.get("message"), f
assert cases["loose"].find("failure") is None
PY
set +e
"$cli" budget "$work/suite" > "$work/suite_budget.txt" 2>&1
rc=$?
set -e
[ $rc -eq 1 ] || fail "budget on the suite: exit $rc"
grep -q '^## Worst case per budget (2 runs)' "$work/suite/budget_report/budget.md" || fail "worst case"
grep -Eq '^\| ace p95 \| tight \| [0-9]+ \|' "$work/suite/budget_report/budget.md" ||
  fail "worst case of ace p95 is the tight run's"
echo "budget_cli: all checks passed"
