#!/usr/bin/env bash
# Every malformed input and command-line mistake of issue 13: exit 2, one message naming what
# and where (file:line:key, or the option and its accepted range in plain numbers), nothing run
# and no result left behind. Also: --help everywhere, and one run per output folder.
#   bad_input.sh CLI SOURCE_DIR WORKDIR
set -uo pipefail
cli=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fails=0 checks=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

# expect CODE PATTERN CMD...: the command exits CODE and its stderr matches PATTERN (grep -E).
expect() {
  local code=$1 pattern=$2
  shift 2
  checks=$((checks + 1))
  local err rc
  err=$("$@" 2>&1 >/dev/null)
  rc=$?
  [ $rc -eq "$code" ] || { fail "$* exited $rc, not $code: $err"; return; }
  grep -qE -- "$pattern" <<<"$err" || fail "$*: message '$err' lacks /$pattern/"
  case "$err" in *"%f"*|*"000000"*|*"stoi"*|*"stod"*|*terminate*|*basic_filebuf*) fail "$*: unfriendly message '$err'" ;; esac
}

demo=$src/scenarios/demo.yaml
# Numbers on the command line: option, text and range in plain numbers.
for v in -1 nan 1e308 2.5; do
  expect 2 "^roverpil run: --seed: .*$v.* \[0, 9007199254740992\]" "$cli" run "$demo" --seed "$v" --out "$work/r" --quiet
done
for v in -5 nan 3.7; do
  expect 2 "^roverpil run: --domain: .*$v.* \[1, 100\]" "$cli" run "$demo" --domain "$v" --out "$work/r" --quiet
done
for v in nan,0 inf,0 1e308,0; do expect 2 "^roverpil plan: --goal: " "$cli" plan --goal "$v"; done
for v in nan inf; do expect 2 "^roverpil plan: --heading: '$v' .*\[-360, 360\]" "$cli" plan --goal 3,0 --heading "$v"; done
for v in 0 -1 nan; do expect 2 "^roverpil suite: --jobs: .*\[1, 64\]" "$cli" suite "$src/scenarios/suites/regression.yaml" --jobs "$v"; done
for v in 0 101 nan; do expect 2 "^roverpil flight: --domain: .*\[1, 100\]" "$cli" flight --domain "$v" --params x; done
expect 2 "^roverpil emu: --pil-domain: 0 is outside \[1, 100\]" "$cli" emu --pil-domain 0 x
for v in nan -1; do expect 2 "^roverpil emu: --pil-watchdog: .*\[1, 3600\]" "$cli" emu --pil-watchdog "$v" x; done
expect 2 "unknown option|not expected" "$cli" run "$demo" --bogus
[ -e "$work/r/summary.json" ] && fail "a refused run left a summary"

# Files: a directory given as the scenario or the program.
expect 2 "^roverpil run: $src/scenarios: not a regular file" "$cli" run "$src/scenarios" --out "$work/d" --quiet
expect 2 "^roverpil emu: PROGRAM $src/scenarios: cannot open \(not a regular file" "$cli" emu "$src/scenarios"

# DEMs: missing, too big for OpenCV, NaN, corrupt -> plan, terrain, drive and scenarios.
python3 - "$work" <<'PY'
import struct, sys
w = sys.argv[1]
def tiff(path, width, height, values=None):
    """A little-endian uncompressed float32 TIFF (one strip)."""
    data = b"" if values is None else struct.pack("<%df" % len(values), *values)
    n = 10
    ifd = 8
    data_at = ifd + 2 + 12 * n + 4
    e = [(256, 4, 1, width), (257, 4, 1, height), (258, 3, 1, 32), (259, 3, 1, 1), (262, 3, 1, 1),
         (273, 4, 1, data_at), (277, 3, 1, 1), (278, 4, 1, height), (279, 4, 1, len(data) or 4),
         (339, 3, 1, 3)]
    b = b"II*\x00" + struct.pack("<I", ifd) + struct.pack("<H", n)
    b += b"".join(struct.pack("<HHII", *x) for x in e) + struct.pack("<I", 0) + data
    open(path, "wb").write(b)
tiff(w + "/huge.tif", 100000, 100000)
nan = float("nan")
tiff(w + "/nan.tif", 3, 3, [0, 0, 0, 0, nan, 0, 0, 0, 0])
open(w + "/nan.json", "w").write('{"res_m": 0.5}')
good = open(w + "/huge.tif", "rb").read()
open(w + "/corrupt.tif", "wb").write(b"II*\x00garbage")
PY
expect 2 "^roverpil plan: --terrain: terrain file '/nonexistent.tif': does not exist" "$cli" plan --terrain dem:/nonexistent.tif --goal 3,0
expect 2 "huge.tif': cannot be read as an image" "$cli" plan --terrain "dem:$work/huge.tif" --goal 3,0
expect 2 "nan.tif': 1 cells are NaN" "$cli" plan --terrain "dem:$work/nan.tif" --goal 3,0
expect 2 "huge.tif': cannot be read as an image" "$cli" terrain --spec "dem:$work/huge.tif" --out "$work/t"
printf -- '- straight: 2\n' > "$work/seq.yaml"
expect 2 "huge.tif': cannot be read as an image" "$cli" drive --terrain "$work/huge.tif" --sequence "$work/seq.yaml" --out "$work/dr"
scenario() {  # NAME LINE...: a one-goal scenario with the given top-level lines
  local name=$1
  shift
  { echo "version: 1"; printf '%s\n' "$@"; printf 'sequence:\n  - autonav_to: {x: 5, y: 0}\n'; } > "$work/$name.yaml"
}
scenario dem_missing 'terrain: "dem:/nonexistent.tif"'
scenario dem_nan "terrain: \"dem:$work/nan.tif\""
scenario dem_corrupt "terrain: \"dem:$work/corrupt.tif\""
expect 2 "dem_missing.yaml:2: key 'terrain': terrain file '/nonexistent.tif': does not exist" "$cli" run "$work/dem_missing.yaml" --out "$work/o1" --quiet
expect 2 "dem_nan.yaml:2: key 'terrain': .*NaN" "$cli" run "$work/dem_nan.yaml" --out "$work/o2" --quiet
expect 2 "dem_corrupt.yaml:2: key 'terrain': .*cannot be read" "$cli" run "$work/dem_corrupt.yaml" --out "$work/o3" --quiet

# Scenario values checked before anything starts.
scenario profile 'terrain: flat' 'flight: emulated' 'emulator_profile: rad999'
expect 2 "profile.yaml:4: key 'emulator_profile': timing profile 'rad999'" "$cli" run "$work/profile.yaml" --out "$work/o4" --quiet
scenario escape 'terrain: flat' 'name: "../../escaped"'
expect 2 "escape.yaml:3: key 'name': names become file names" "$cli" run "$work/escape.yaml" --quiet
scenario slash 'terrain: flat' 'name: "a/b"'
expect 2 "slash.yaml:3: key 'name'" "$cli" run "$work/slash.yaml" --quiet
scenario newline 'terrain: flat' 'name: "a\nb"'
expect 2 "newline.yaml:3: key 'name'" "$cli" run "$work/newline.yaml" --quiet
scenario seed 'terrain: flat' 'seed: 2.5'
expect 2 "seed.yaml:3: key 'seed': 2.5 is not a whole number" "$cli" run "$work/seed.yaml" --quiet
[ -e "$work/../escaped" ] || [ -e "$src/escaped" ] && fail "a scenario name escaped out/"

# Campaign: trials must be whole.
printf 'version: 1\nname: c\ntrials: 1.5\nterrain_classes: {benign: {cfa: [0.05, 0.1], slope_deg: [0, 5]}}\nvariants: {base: {}}\n' > "$work/camp.yaml"
expect 2 "camp.yaml:3: key 'trials': 1.5 is not a whole number" "$cli" campaign "$work/camp.yaml" --out "$work/co"

# Suite: a missing or malformed entry, or an unwritable --junit, is found before any run starts.
printf 'version: 1\nname: s\nscenarios:\n  - %s\n  - missing.yaml\n' "$demo" > "$work/suite.yaml"
expect 2 "suite.yaml:5: key 'scenarios': entry missing.yaml: .*no such file" "$cli" suite "$work/suite.yaml" --out "$work/so"
printf 'version: 1\nname: s\nscenarios:\n  - %s\n  - escape.yaml\n' "$demo" > "$work/suite2.yaml"
expect 2 "suite2.yaml:5: key 'scenarios': entry escape.yaml" "$cli" suite "$work/suite2.yaml" --out "$work/so"
expect 2 "^roverpil suite: --junit /nonexistent/dir/j.xml: cannot be written" "$cli" suite "$src/scenarios/suites/regression.yaml" --junit /nonexistent/dir/j.xml --out "$work/so"
expect 2 "^roverpil suite: --junit .: is a directory" "$cli" suite "$src/scenarios/suites/regression.yaml" --junit . --out "$work/so"
[ -e "$work/so" ] && fail "a refused suite started runs"

# terrain options: declared ones (CLI11), each mistake named with its range.
expect 2 "^roverpil terrain: --spec excludes --cfa" "$cli" terrain --spec flat --cfa 0.1 --out "$work/t"
expect 2 "^roverpil terrain: --size: '2y3' is not XxY" "$cli" terrain --spec flat --size 2y3 --out "$work/t"
expect 2 "^roverpil terrain: --size: 0x0: X and Y must each lie in \\[0.1, 10000\\]" "$cli" terrain --spec flat --size 0x0 --out "$work/t"
expect 2 "^roverpil terrain: --res: 'nan' is not a number in \\[0.005, 1\\]" "$cli" terrain --spec flat --res nan --out "$work/t"
expect 2 "^roverpil terrain: --out is required" "$cli" terrain --spec flat
expect 2 "^roverpil terrain: need --cfa, --slope and --seed" "$cli" terrain --cfa 0.1 --out "$work/t"
expect 2 "random:cfa=0.9,slope=5,seed=1" "$cli" terrain --cfa 0.9 --slope 5 --seed 1 --out "$work/t"
[ -e "$work/t" ] && fail "a refused terrain command wrote its folder"

# --help everywhere: exit 0, options listed.
for c in run suite campaign flight plan emu drive terrain demo watch bench; do
  checks=$((checks + 1))
  out=$("$cli" "$c" --help 2>&1)
  rc=$?
  [ $rc -eq 0 ] && grep -q -- "--help" <<<"$out" || fail "$c --help exited $rc: $out"
done

# One run per output folder: the second is refused up front, the first completes.
"$cli" run "$demo" --flight native --out "$work/same" --quiet >"$work/same.log" 2>&1 &
first=$!
# The lock is taken once the terrain is made (seconds on a loaded machine): wait for it, for as
# long as the first run lives (120 s at most), so that the second is the one to find it.
for _ in $(seq 2400); do
  [ -e "$work/same/.roverpil.lock" ] || ! kill -0 $first 2>/dev/null && break
  sleep 0.05
done
[ -e "$work/same/.roverpil.lock" ] || fail "the first run on the shared folder never took its lock"
expect 2 "^roverpil run: --out $work/same: another roverpil run is writing there" "$cli" run "$demo" --flight native --out "$work/same" --quiet
wait $first || fail "the first run on the shared folder exited $?: $(tail -n 3 "$work/same.log")"
[ -s "$work/same/summary.json" ] || fail "the first run on the shared folder left no summary"

echo "bad_input: $((checks - fails)) of $checks checks passed"
[ $fails -eq 0 ]
