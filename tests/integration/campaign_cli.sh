#!/usr/bin/env bash
# roverpil campaign end to end (native flight): the trials, the aggregates, determinism, bad input.
#   campaign_cli.sh CLI WORKDIR
set -euo pipefail
cli=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
cat > "$work/mini.yaml" <<'YAML'
version: 1
name: mini
trials: 1
goal_m: 6
seed: 3
terrain_classes:
  benign: {cfa: [0.02, 0.05], slope_deg: [0, 5]}
  complex: {class: complex, cfa: [0.0, 0.12], slope_deg: [0, 25]}
variants:
  baseline: {heuristic: none}
  gradient: {heuristic: gradient}
YAML

# 1. One run per class, trial and variant; the variants of a trial share its terrain; the
#    aggregates are those of the rows.
"$cli" campaign "$work/mini.yaml" --out "$work/a" >/dev/null 2>&1 || fail "campaign exited $?"
python3 - "$work/a" <<'PY' || fail "campaign results"
import csv, json, math, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(d + "/trials.csv")))
assert len(rows) == 4, len(rows)
by = {}
for r in rows:
    by.setdefault((r["class"], r["trial"]), set()).add(r["terrain"])
    assert r["exit_code"] in ("0", "1"), r
assert all(len(t) == 1 for t in by.values()), "variants of a trial on different terrains"
assert len({next(iter(t)) for t in by.values()}) == 2, "classes share a terrain"
j = json.load(open(d + "/campaign.json"))["results"]
for r in ("benign", "complex"):
    for v in ("baseline", "gradient"):
        mine = [x for x in rows if x["class"] == r and x["variant"] == v]
        ok = sum(x["outcome"] == "reached_goal" for x in mine) / len(mine)
        assert abs(j[r][v]["success_rate"] - ok) < 1e-12, (r, v, j[r][v], ok)
        cyc = sum(int(x["cycles"]) for x in mine)
        assert j[r][v]["cycles"] == cyc
        # Weighted success: the trials' weights from their CFA and slope (cfa_scale 0.05,
        # slope_scale_deg 5), and a Wilson interval that holds the rate.
        w = [math.exp(-max(0, float(x["cfa"]) - 0.07) / 0.05 - max(0, float(x["slope_deg"]) - 15) / 5)
             for x in mine]
        assert all(abs(a - float(x["weight"])) < 1e-6 * a for a, x in zip(w, mine)), mine
        ws = sum(a for a, x in zip(w, mine) if x["outcome"] == "reached_goal") / sum(w)
        m = j[r][v]["weighted"]
        assert abs(m["success_rate"] - ws) < 1e-6, (m, ws)
        lo, hi = m["success_ci95"]
        assert 0 <= lo <= m["success_rate"] <= hi <= 1 and hi - lo > 0.05, m
# The complex class draws only the paper's complex terrain.
for x in rows:
    if x["class"] == "complex":
        assert float(x["cfa"]) > 0.07 or float(x["slope_deg"]) > 15, x
PY

# 2. Determinism: the campaign again gives byte-identical results, recording its frames or not;
#    each trial's frames, replayed with its variant's heuristic, spend the run's ACE evaluations
#    cycle for cycle (what the learned heuristic's replay table stands on).
"$cli" campaign "$work/mini.yaml" --out "$work/b" --record-frames >/dev/null 2>&1 ||
  fail "second campaign exited $?"
cmp "$work/a/campaign.json" "$work/b/campaign.json" || fail "campaign.json differs"
cmp "$work/a/trials.csv" "$work/b/trials.csv" || fail "trials.csv differs"
for t in benign_0_baseline:none complex_0_baseline:none benign_0_gradient:gradient complex_0_gradient:gradient; do
  run="$work/b/trials/${t%%:*}"
  [ -s "$run/frames.rpfr" ] || fail "$run: no frames recorded"
  "$cli" replay "$run" --heuristic "${t##*:}" --out "$run/replay.csv" >/dev/null 2>&1 || fail "replay of $run exited $?"
  python3 - "$run/cycles.csv" "$run/replay.csv" <<'PY' || fail "replay of $run spent other ACE evaluations"
import csv, sys
ran, replayed = ([r["ace_evaluations"] for r in csv.DictReader(open(p))] for p in sys.argv[1:3])
assert ran and ran == replayed, (ran, replayed)
PY
done

# 3. A malformed campaign: exit 2, naming file, line and key; nothing written.
sed 's/^goal_m: 6/goal_m: 6\ngaol: 3/' "$work/mini.yaml" > "$work/bad.yaml"
set +e
err=$("$cli" campaign "$work/bad.yaml" --out "$work/bad" 2>&1 >/dev/null); rc=$?
set -e
[ $rc -eq 2 ] || fail "malformed campaign exited $rc"
grep -q "bad.yaml:5: key 'gaol': unknown key" <<<"$err" || fail "message: $err"
[ ! -e "$work/bad/campaign.json" ] || fail "a malformed campaign left results"
# 4. A class whose ranges hold none of its paper class: exit 2 at the class.
sed 's/complex: {class: complex, cfa: \[0.0, 0.12\], slope_deg: \[0, 25\]}/complex: {class: complex, cfa: [0.0, 0.05], slope_deg: [0, 10]}/' \
  "$work/mini.yaml" > "$work/noclass.yaml"
set +e
err=$("$cli" campaign "$work/noclass.yaml" --out "$work/noclass" 2>&1 >/dev/null); rc=$?
set -e
[ $rc -eq 2 ] || fail "impossible class exited $rc"
grep -q "hold no complex terrain" <<<"$err" || fail "message: $err"
# 5. Duplicate names are errors at their line (yaml-cpp keeps both entries of a duplicated key;
#    the strict reader refuses the second): a variant, a class, and two trials that would share a
#    folder (class "a_0_x" with variant "v" against class "a" with variant "x_0_v").
expect_bad() {  # FILE MESSAGE
  set +e
  err=$("$cli" campaign "$1" --out "$work/dup" 2>&1 >/dev/null); rc=$?
  set -e
  [ $rc -eq 2 ] || fail "$1 exited $rc"
  grep -qF "$2" <<<"$err" || fail "message for $1: $err"
}
sed 's/^  gradient: {heuristic: gradient}/  baseline: {heuristic: gradient}/' "$work/mini.yaml" > "$work/dupv.yaml"
expect_bad "$work/dupv.yaml" "dupv.yaml:11: key 'variants.baseline': given twice"
sed 's/^  complex: {class: complex/  benign: {class: complex/' "$work/mini.yaml" > "$work/dupc.yaml"
expect_bad "$work/dupc.yaml" "dupc.yaml:8: key 'terrain_classes.benign': given twice"
sed 's/^  benign: /  a_0_x: /; s/^  complex: /  a: /; s/^  baseline: /  v: /; s/^  gradient: /  x_0_v: /' \
  "$work/mini.yaml" > "$work/clash.yaml"
expect_bad "$work/clash.yaml" "clash.yaml:11: key 'variants.x_0_v': class 'a' with variant 'x_0_v' and class 'a_0_x' with variant 'v' both name trial a_0_x_0_v"
# 6. A suite that lists one scenario twice: exit 2 at the second entry.
printf 'version: 1\nname: twice\nscenarios:\n  - %s\n  - %s\n' "$work/a/trials/benign_0_baseline.yaml" \
  "$work/a/trials/benign_0_baseline.yaml" > "$work/twice.yaml"
set +e
err=$("$cli" suite "$work/twice.yaml" --out "$work/twice" 2>&1 >/dev/null); rc=$?
set -e
[ $rc -eq 2 ] && grep -q "twice.yaml:5: key 'scenarios': two entries named 'benign_0_baseline'" <<<"$err" ||
  fail "suite duplicate: $rc $err"
echo "campaign_cli: 6 checks passed"
