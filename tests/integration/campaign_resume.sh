#!/usr/bin/env bash
# A campaign loses nothing (issue 11): SIGKILL one trial's run and then the campaign process
# midway, collect what finished (incomplete, the killed trials counted apart, never as failures),
# rerun into the same folder (the finished trial is kept, not rerun) and require trials.csv and
# campaign.json byte-identical to an uninterrupted campaign's.
#   campaign_resume.sh CLI WORKDIR SHIPPED_MODEL
set -euo pipefail
cli=$1 work=$2 model=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
cat > "$work/mini.yaml" <<'YAML'
version: 1
name: resume
trials: 2
goal_m: 6
seed: 5
terrain_classes:
  benign: {cfa: [0.02, 0.05], slope_deg: [0, 5]}
variants:
  baseline: {heuristic: none}
  gradient: {heuristic: gradient}
YAML

# 1. The uninterrupted reference.
"$cli" campaign "$work/mini.yaml" --jobs 2 --out "$work/ref" >/dev/null 2>"$work/ref.err" ||
  fail "reference campaign exited $? ($(cat "$work/ref.err"))"

# 2. One run at a time; once the first trial has finished, SIGKILL the running trial, then the
#    campaign while its next trial runs (that one dies with it: PR_SET_PDEATHSIG).
"$cli" campaign "$work/mini.yaml" --jobs 1 --out "$work/b" >/dev/null 2>"$work/b1.err" &
campaign=$!
running_trial() { pgrep -P "$campaign" -f ' run ' | head -1; }
for _ in $(seq 600); do
  [ -n "$(ls "$work"/b/trials/*/exit_code 2>/dev/null)" ] && [ -n "$(running_trial)" ] && break
  sleep 0.1
done
[ -n "$(ls "$work"/b/trials/*/exit_code 2>/dev/null)" ] || fail "no trial finished in 60 s"
first=$(ls "$work"/b/trials/*/exit_code | head -1)
first=$(dirname "$first")
trial=$(running_trial)
[ -n "$trial" ] || fail "no trial running after the first"
kill -9 "$trial"
for _ in $(seq 100); do
  next=$(running_trial)
  [ -n "$next" ] && [ "$next" != "$trial" ] && break
  sleep 0.1
done
kill -9 "$campaign" 2>/dev/null || fail "the campaign died before it was killed: $(cat "$work/b1.err")"
wait "$campaign" 2>/dev/null || true
sleep 0.5
[ ! -e "$work/b/campaign.json" ] || fail "a killed campaign left campaign.json"
stat -c '%i %Y' "$first/summary.json" > "$work/first.stat"

# 3. Collect what finished: exit 3, incomplete, the missing trials not run (not failed).
set +e
"$cli" campaign "$work/mini.yaml" --out "$work/b" --collect >/dev/null 2>&1; rc=$?
set -e
[ $rc -eq 3 ] || fail "collect of an incomplete campaign exited $rc"
python3 - "$work/b" <<'PY' || fail "incomplete campaign.json"
import csv, json, sys
d = sys.argv[1]
j = json.load(open(d + "/campaign.json"))
rows = list(csv.DictReader(open(d + "/trials.csv")))
assert j["complete"] is False, j["complete"]
ran = [r for r in rows if r["outcome"] != "not_run"]
assert 1 <= len(ran) <= 2 and j["trials_run"] == len(ran), (len(ran), j["trials_run"])
assert j["trials_not_run"] == 4 - len(ran) and j["trials"] == 4
killed = [r for r in rows if r["exit_code"] not in ("0", "1", "-1")]
assert all(r["outcome"] == "not_run" for r in killed), killed
for v, agg in j["results"]["benign"].items():
    mine = [r for r in ran if r["variant"] == v]
    assert agg["trials_run"] == len(mine) and agg["trials_not_run"] == 2 - len(mine), (v, agg)
    assert "not_run" not in agg["outcomes"], agg["outcomes"]
    ok = sum(r["outcome"] == "reached_goal" for r in mine)
    assert agg["success_rate"] == (ok / len(mine) if mine else 0), (v, agg["success_rate"], ok)
PY

# roverpil report says so too.
"$cli" report "$work/b" --out "$work/b_report" >/dev/null || fail "report of an incomplete campaign"
grep -q "of 4 ran; \*\*incomplete\*\*" "$work/b_report/report.md" || fail "report: $(head -5 "$work/b_report/report.md")"

# 4. Resume: the finished trial is kept (its files untouched), the rest run, and the results are
#    those of the uninterrupted campaign, byte for byte.
"$cli" campaign "$work/mini.yaml" --jobs 2 --out "$work/b" >"$work/b2.out" 2>"$work/b2.err" ||
  fail "resumed campaign exited $? ($(cat "$work/b2.err"))"
cmp -s "$work/first.stat" <(stat -c '%i %Y' "$first/summary.json") || fail "a finished trial ran again"
grep -q "kept" "$work/b2.err" || fail "the resume does not say what it kept: $(cat "$work/b2.err")"
cmp "$work/ref/trials.csv" "$work/b/trials.csv" || fail "trials.csv differs from the uninterrupted run"
cmp "$work/ref/campaign.json" "$work/b/campaign.json" || fail "campaign.json differs"
python3 -c "import json,sys; assert json.load(open(sys.argv[1]))['complete'] is True" \
  "$work/b/campaign.json" || fail "resumed campaign not complete"

# 5. The progress line is on stderr (with done, running, to go and an ETA), never in results.
grep -Eq "campaign resume: [0-9]+ of 4 done \([0-9]+ kept\), [0-9]+ running, [0-9]+ to go, (ETA|finished)" \
  "$work/b2.err" || fail "no progress line: $(cat "$work/b2.err")"
grep -q "to go" "$work/b2.out" "$work/b/trials.csv" "$work/b/campaign.json" &&
  fail "progress in stdout or results"

# 6. An edited campaign reruns exactly the trials it changed (the gradient variant's), keeping the
#    others.
sed 's/gradient: {heuristic: gradient}/gradient: {heuristic: gradient, min_evaluations: 0}/' \
  "$work/mini.yaml" > "$work/edited.yaml"
"$cli" campaign "$work/edited.yaml" --jobs 2 --out "$work/b" >/dev/null 2>"$work/b3.err" ||
  fail "edited campaign exited $?"
grep -q "2 runs to go, 2 kept" "$work/b3.err" || fail "edited campaign: $(head -1 "$work/b3.err")"
grep -q "min_evaluations: 0" "$work/b/trials/benign_0_gradient.yaml" || fail "scenario not rewritten"
# Collected against the original file, the edited trials' results are not its trials': not run.
set +e
"$cli" campaign "$work/mini.yaml" --out "$work/b" --collect >/dev/null 2>&1; rc=$?
set -e
[ $rc -eq 3 ] || fail "collect against the original file exited $rc"
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['trials_not_run'] == 2, j['trials_not_run']" \
  "$work/b/campaign.json" || fail "stale results counted"

# 7. A learned variant's trials name the model they ran with (runs take the shipped model, which
#    no scenario names): a trial recorded with another model runs again, the others are kept.
cat > "$work/learned.yaml" <<'YAML'
version: 1
name: learned_resume
trials: 1
goal_m: 4
seed: 5
terrain_classes:
  benign: {cfa: [0.02, 0.05], slope_deg: [0, 5]}
variants:
  baseline: {heuristic: none}
  learned: {heuristic: learned}
YAML
"$cli" campaign "$work/learned.yaml" --jobs 2 --out "$work/l" >/dev/null 2>"$work/l1.err" ||
  fail "learned campaign exited $? ($(cat "$work/l1.err"))"
want=$(python3 -c "import os, sys, zlib; p = sys.argv[1]; print('# learned model: %s, CRC-32 %08x' % (os.path.basename(p), zlib.crc32(open(p, 'rb').read())))" "$model")
[ "$(head -1 "$work/l/trials/benign_0_learned.yaml")" = "$want" ] ||
  fail "learned trial: '$(head -1 "$work/l/trials/benign_0_learned.yaml")', expected '$want'"
grep -q "learned model" "$work/l/trials/benign_0_baseline.yaml" && fail "the baseline trial names a model"
sed -i '1s/CRC-32 [0-9a-f]*/CRC-32 00000000/' "$work/l/trials/benign_0_learned.yaml"
"$cli" campaign "$work/learned.yaml" --jobs 2 --out "$work/l" >/dev/null 2>"$work/l2.err" ||
  fail "learned campaign rerun exited $?"
grep -q "1 runs to go, 1 kept" "$work/l2.err" || fail "another model's trial: $(head -1 "$work/l2.err")"
[ "$(head -1 "$work/l/trials/benign_0_learned.yaml")" = "$want" ] || fail "learned trial not rewritten"
echo "campaign_resume: 7 checks passed"
