#!/usr/bin/env bash
# roverpil dataset end to end on one short baseline run: the terrain file and its contents
# (read by the training code's reader), resuming, and bad input.
#   dataset_cli.sh CLI LEARN_DIR WORKDIR
set -euo pipefail
cli=$1 learn=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
cat > "$work/one.yaml" <<'YAML'
version: 1
name: one
trials: 1
goal_m: 4
seed: 5
terrain_classes:
  complex: {class: complex, cfa: [0.0, 0.20], slope_deg: [0, 25]}
variants:
  baseline: {heuristic: none}
  gradient: {heuristic: gradient}
YAML
"$cli" dataset "$work/one.yaml" --maps 2 --out "$work/d" >"$work/log.txt" 2>&1 ||
  fail "dataset exited $? ($(tail -3 "$work/log.txt"))"
/usr/bin/python3 - "$learn" "$work/d" <<'PY' || fail "terrain file"
import json, os, sys
import numpy as np
sys.path.insert(0, sys.argv[1])
import rpformats
d = sys.argv[2]
t = rpformats.read_terrain(d + "/terrains/complex_0.rpds")
assert t["class"] == "complex" and t["validation"] and t["map_cells"] == 160 and t["grid"] == 80
assert len(t["samples"]) == min(2, t["run_cycles"]) and t["run_cycles"] >= 2, t["run_cycles"]
cycles = [s["cycle"] for s in t["samples"]]
assert cycles == sorted(set(cycles)), cycles
for s in t["samples"]:
    v = s["verdicts"]
    assert v.max() <= 7 and (v == 0).any() and (v == 1).any(), np.bincount(v.ravel())
    # The rover stands on mapped, drivable ground: its own cell is labelled for some heading.
    assert not np.isnan(s["heights"][80, 80]), "no height under the rover"
m = json.load(open(d + "/dataset.json"))
assert m["maps_per_terrain"] == 2 and m["terrains"] == 1, m
assert not os.path.exists(d + "/runs/complex_0/frames.rpfr"), "frames kept after labelling"
PY
cp "$work/d/terrains/complex_0.rpds" "$work/first.rpds"
# Resuming: nothing left to do, the file untouched; another --maps for the folder is refused.
"$cli" dataset "$work/one.yaml" --maps 2 --out "$work/d" 2>"$work/log2.txt" || fail "resume exited $?"
grep -q "0 to do" "$work/log2.txt" || fail "resume redid work: $(cat "$work/log2.txt")"
cmp -s "$work/first.rpds" "$work/d/terrains/complex_0.rpds" || fail "resume changed the file"
rc=0; "$cli" dataset "$work/one.yaml" --maps 3 --out "$work/d" 2>"$work/err.txt" || rc=$?
[ "$rc" -eq 2 ] && grep -q "maps_per_terrain" "$work/err.txt" || fail "--maps change: exit $rc"
# Determinism: a fresh folder gives the same bytes.
"$cli" dataset "$work/one.yaml" --maps 2 --out "$work/e" >/dev/null 2>&1 || fail "second dataset"
cmp -s "$work/first.rpds" "$work/e/terrains/complex_0.rpds" || fail "dataset not deterministic"
# A campaign without a baseline variant.
sed 's/  baseline: {heuristic: none}//' "$work/one.yaml" >"$work/nobase.yaml"
rc=0; "$cli" dataset "$work/nobase.yaml" --out "$work/f" 2>"$work/err.txt" || rc=$?
[ "$rc" -eq 2 ] && grep -q "baseline" "$work/err.txt" || fail "no baseline: exit $rc"
echo "dataset cli: ok"
