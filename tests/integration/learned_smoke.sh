#!/usr/bin/env bash
# The learned heuristic end to end on the repository's tiny fixture: `roverpil train` for one
# epoch (nothing large), the weight file against its golden file in C++, and the model round-
# tripped through the flight (roverpil plan, flight-cycle), with the boot-time refusals.
#   learned_smoke.sh CLI FLIGHT_CYCLE LEARNED_GOLDEN FIXTURE_DIR WORKDIR
set -euo pipefail
cli=$1 cycle=$2 golden=$3 fixture=$4 work=$5
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

# 1. One epoch on the fixture; seeded: a second run writes the same bytes.
"$cli" train "$fixture" --out "$work/m.rplh" --epochs 1 --seed 3 >"$work/train.txt" 2>&1 ||
  fail "train exited $? ($(tail -3 "$work/train.txt"))"
"$cli" train "$fixture" --out "$work/again.rplh" --epochs 1 --seed 3 >/dev/null 2>&1 ||
  fail "second train exited $?"
cmp -s "$work/m.rplh" "$work/again.rplh" || fail "training is not reproducible"
/usr/bin/python3 - "$work/m.json" <<'PY' || fail "metadata"
import json, sys
m = json.load(open(sys.argv[1]))
v = m["validation"]
for k in ("accuracy", "recall", "precision", "f1", "auc"):
    assert k in v, k
assert 0.0 <= v["accuracy"] <= 1.0 and v["cells"] > 0, v
assert m["dataset"]["terrains_train"] == 1 and m["dataset"]["terrains_validation"] == 2, m["dataset"]
assert len(m["curve"]) == 1 and m["command"].startswith("roverpil train"), m
assert m["multiply_adds"] == 49254400, m["multiply_adds"]
PY

# Interrupted and resumed, training writes the bytes of an uninterrupted run; a checkpoint of
# other settings is refused, not resumed.
"$cli" train "$fixture" --out "$work/two.rplh" --epochs 2 --seed 3 >/dev/null 2>&1 ||
  fail "two-epoch train exited $?"
rc=0; "$cli" train "$fixture" --out "$work/resumed.rplh" --epochs 2 --seed 3 --stop-after 1 \
  >"$work/stop.txt" 2>&1 || rc=$?
[ "$rc" -eq 3 ] && [ -e "$work/resumed.ckpt" ] && [ ! -e "$work/resumed.rplh" ] ||
  fail "--stop-after 1: exit $rc, $(tail -2 "$work/stop.txt")"
rc=0; "$cli" train "$fixture" --out "$work/resumed.rplh" --epochs 2 --seed 4 >"$work/other.txt" 2>&1 || rc=$?
[ "$rc" -eq 2 ] && grep -q "checkpoint of other settings" "$work/other.txt" ||
  fail "checkpoint of another seed: exit $rc, $(tail -2 "$work/other.txt")"
"$cli" train "$fixture" --out "$work/resumed.rplh" --epochs 2 --seed 3 >"$work/resume.txt" 2>&1 ||
  fail "resumed train exited $?"
grep -q "resuming" "$work/resume.txt" || fail "the rerun did not resume: $(head -2 "$work/resume.txt")"
cmp -s "$work/two.rplh" "$work/resumed.rplh" && cmp -s "$work/two.golden" "$work/resumed.golden" ||
  fail "a resumed training differs from an uninterrupted one"
[ ! -e "$work/resumed.ckpt" ] || fail "the checkpoint outlived the finished model"

# A dataset whose dataset.json does not say which ACE labelled it trains only when told.
mkdir -p "$work/norev" && cp -r "$fixture/terrains" "$work/norev/"
/usr/bin/python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); del j["ace_revision"]; json.dump(j, open(sys.argv[2], "w"))' \
  "$fixture/dataset.json" "$work/norev/dataset.json"
rc=0; "$cli" train "$work/norev" --out "$work/norev.rplh" --epochs 1 >"$work/norev.txt" 2>&1 || rc=$?
[ "$rc" -eq 2 ] && grep -q "no ace_revision" "$work/norev.txt" && [ ! -e "$work/norev.rplh" ] ||
  fail "dataset without an ACE revision: exit $rc, $(cat "$work/norev.txt")"

# 2. The flight's inference equals PyTorch's on the golden heightmap.
"$golden" "$work/m.rplh" "$work/m.golden" >"$work/golden.txt" || fail "golden: $(cat "$work/golden.txt")"

# 3. The model through the flight: a planning cycle ranks with it; flight-cycle on the recorded
#    cycle computes the same logits (same CRC) and the same decision.
spec="random:cfa=0.15,slope=12,seed=11"
"$cli" plan --terrain "$spec" --goal 15,10 --heuristic learned --model "$work/m.rplh" \
  --record "$work/c.rpcy" --json >"$work/plan.json" || fail "plan exited $?"
"$cycle" "$work/c.rpcy" --model "$work/m.rplh" >"$work/cycle.json" || fail "flight-cycle exited $?"
/usr/bin/python3 - "$work/plan.json" "$work/cycle.json" <<'PY' || fail "round trip"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["heuristic"] == b["heuristic"] == "learned", (a["heuristic"], b["heuristic"])
assert a["learned"]["logits_crc32"] == b["learned"]["logits_crc32"], (a["learned"], b["learned"])
assert a["selected"] == b["selected"] and a["ace_evaluations"] == b["ace_evaluations"]
assert "heuristic" in a["phase_seconds"], a["phase_seconds"]
PY

# 4. Refusals at boot: a damaged file, and the learned heuristic with no model at all.
/usr/bin/python3 - "$work/m.rplh" "$work/bad.rplh" <<'PY'
import sys
b = bytearray(open(sys.argv[1], "rb").read())
b[len(b) // 2] ^= 0x10
open(sys.argv[2], "wb").write(b)
PY
rc=0; "$cycle" "$work/c.rpcy" --model "$work/bad.rplh" >/dev/null 2>"$work/err.txt" || rc=$?
[ "$rc" -eq 2 ] && grep -q "CRC" "$work/err.txt" || fail "damaged model: exit $rc, $(cat "$work/err.txt")"
rc=0; "$cycle" "$work/c.rpcy" >/dev/null 2>"$work/err.txt" || rc=$?
[ "$rc" -eq 2 ] && grep -q "no model" "$work/err.txt" || fail "no model: exit $rc, $(cat "$work/err.txt")"
echo "learned smoke: trained, golden $(cat "$work/golden.txt")"
