#!/usr/bin/env bash
# roverpil report on the shipped small campaign (tests/integration/fixtures/campaign_small): a PNG
# per class and a Markdown report that says how many trials ran and where, the paper's numbers
# beside ours with --paper only; a folder without a campaign is exit 2.
#   report_cli.sh CLI FIXTURE WORKDIR
set -euo pipefail
cli=$1 fixture=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
"$cli" report "$fixture" --out "$work/paper" --paper >/dev/null || fail "report --paper exited $?"
"$cli" report "$fixture" --out "$work/ours" >/dev/null || fail "report exited $?"
python3 - "$fixture" "$work" <<'PY' || fail "report contents"
import json, sys
fixture, work = sys.argv[1:]
j = json.load(open(fixture + "/campaign.json"))
for d in ("paper", "ours"):
    md = open(f"{work}/{d}/report.md").read()
    assert f"trials: {j['trials_run']} of {j['trials']} ran" in md, md[:400]
    assert f"folder: `{fixture}`" in md
    for cls, variants in j["results"].items():
        png = open(f"{work}/{d}/{cls}.png", "rb").read()
        assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20000, (cls, len(png))
        assert f"![{cls}]({cls}.png)" in md
        for v, agg in variants.items():
            # Our success rate with its Wilson interval, as campaign.json has it.
            lo, hi = agg["unweighted"]["success_ci95"]
            cell = f"{100 * agg['success_rate']:.1f} % [{100 * lo:.1f}, {100 * hi:.1f}]"
            assert f"| {v} | {agg['trials_run']} of {agg['trials']} | {cell} |" in md, (v, cell)
paper = open(f"{work}/paper/report.md").read()
assert "| baseline | baseline | 69.9 % | 25.4 % | 377 | 20.0 % |" in paper, paper
assert "exp. 2 gradient | 63.1 %" in paper
assert "FACTS.md" not in open(f"{work}/ours/report.md").read()
PY
set +e
err=$("$cli" report "$work/nowhere" 2>&1 >/dev/null); rc=$?
set -e
[ $rc -eq 2 ] && grep -q "nowhere/campaign.json: no such file" <<<"$err" || fail "no campaign: $rc $err"
echo "report_cli: 3 checks passed"
