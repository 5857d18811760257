#!/usr/bin/env bash
# `roverpil drive` end to end: bad input exits 2 naming file, line and key, with no outputs; a
# run writes its three files (no .partial-* left) and the same seed gives byte-identical files.
# Usage: drive_cli_test.sh ROVERPIL_CLI SOURCE_DIR
set -u
cli=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

printf -- '- straight: 1\n- arc: {curvature: 0.1, lenght: 3}\n' > "$work/bad.yaml"
"$cli" drive --terrain flat --sequence "$work/bad.yaml" --out "$work/bad" 2> "$work/err"
rc=$?
[ $rc -eq 2 ] || fail "bad sequence: exit $rc, expected 2"
grep -q "bad.yaml:2: key 'arc.lenght': unknown key" "$work/err" || fail "message: $(cat "$work/err")"
[ ! -e "$work/bad/safety.json" ] || fail "bad input left outputs"

seq="$src/scenarios/sequences/example.yaml"
terrain="random:cfa=0.03,slope=5,seed=3,clear=3"
for run in a b; do
  "$cli" drive --terrain "$terrain" --sequence "$seq" --out "$work/$run" --seed 4 2> "$work/log_$run"
  rc=$?
  [ $rc -eq 0 ] || fail "drive $run: exit $rc: $(cat "$work/log_$run")"
done
for f in trajectory.csv path.png safety.json; do
  [ -s "$work/a/$f" ] || fail "missing $f"
  cmp -s "$work/a/$f" "$work/b/$f" || fail "$f differs between two runs with the same seed"
done
ls -A "$work/a" | grep -q '^\.partial-' && fail "temporary files left behind"
head -1 "$work/a/trajectory.csv" | grep -q '^t_s,maneuver,x_m,y_m,z_m,heading_deg,roll_deg,pitch_deg' \
  || fail "trajectory header: $(head -1 "$work/a/trajectory.csv")"
grep -q '"outcome": "sequence_complete"' "$work/a/safety.json" || fail "outcome"
echo "PASS"
