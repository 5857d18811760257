#!/usr/bin/env bash
# roverpil run end to end: ground and native flight as two processes over DDS (loopback).
#   run_cli.sh CLI SCENARIO WORKDIR
set -euo pipefail
cli=$1 scenario=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
field() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"; }

# 1. The scenario reaches its goal and meets its expectations (exit 0).
"$cli" run "$scenario" --flight native --out "$work/a" --quiet >/dev/null || fail "run exited $?"
[ "$(field "$work/a/summary.json" outcome)" = reached_goal ] || fail "outcome $(field "$work/a/summary.json" outcome)"
[ "$(field "$work/a/summary.json" complete)" = True ] || fail "summary not complete"
head -1 "$work/a/cycles.csv" | grep -q '^cycle,t_capture_s,t_ready_s,t_issue_s,planning_time_s,budget_s' || fail "cycles.csv header"

# 2. Determinism: the same scenario again (another DDS domain) gives byte-identical results.
"$cli" run "$scenario" --flight native --out "$work/b" --quiet >/dev/null || fail "second run exited $?"
cmp "$work/a/summary.json" "$work/b/summary.json" || fail "summary.json differs between runs"
cmp "$work/a/cycles.csv" "$work/b/cycles.csv" || fail "cycles.csv differs between runs"
cmp "$work/a/trajectory.csv" "$work/b/trajectory.csv" || fail "trajectory.csv differs between runs"

# 3. A malformed scenario: exit 2, naming file, line and key. A domain the lease refuses: exit 2.
set +e
err=$("$cli" run "$scenario" --out "$work/dom" --quiet --domain 150 2>&1 >/dev/null); rc=$?
set -e
[ $rc -eq 2 ] || fail "--domain 150 exited $rc"
grep -q "outside \[1, 100\]" <<<"$err" || fail "--domain message: $err"
printf 'version: 1\nterrain: flat\nsequence:\n  - autonav_to: {x: 5, y: 0, tolerence: 1}\n' > "$work/bad.yaml"
set +e
err=$("$cli" run "$work/bad.yaml" --out "$work/bad" --quiet 2>&1 >/dev/null); rc=$?
set -e
[ $rc -eq 2 ] || fail "malformed scenario exited $rc"
grep -q "bad.yaml:4: key 'autonav_to.tolerence': unknown key" <<<"$err" || fail "message: $err"
[ ! -e "$work/bad/summary.json" ] || fail "a malformed scenario left a summary"

# start_native SCENARIO OUT: a native run in the background (its pid in $run), and its flight
# process once started (in $pid).
start_native() {
  "$cli" run "$1" --flight native --out "$2" --quiet >/dev/null 2>&1 &
  run=$!
  pid=
  for _ in $(seq 100); do
    pid=$(pgrep -f -- "$2/flight_params.rpcy" || true)
    [ -n "$pid" ] && break
    sleep 0.05
  done
  [ -n "$pid" ] || fail "the flight process of $2 never started"
  sleep 0.3
}

# 4. The flight killed mid-run: flight_unresponsive, exit 3, summary marked incomplete.
start_native "$scenario" "$work/kill"
kill -9 $pid
set +e
wait $run; rc=$?
set -e
[ $rc -eq 3 ] || fail "killed flight: run exited $rc"
[ "$(field "$work/kill/summary.json" outcome)" = flight_unresponsive ] || fail "killed flight: outcome"
[ "$(field "$work/kill/summary.json" complete)" = False ] || fail "killed flight: summary not marked incomplete"
# 5. The flight stopped (SIGSTOP: alive, not running, not waiting for a CPU) is unresponsive once
#    the watchdog (3 s here) has passed; the watchdog only stretches for a flight starved of CPU.
sed 's/^timing: {/timing: {watchdog_s: 3, /' "$scenario" > "$work/stop.yaml"
grep -q "watchdog_s: 3" "$work/stop.yaml" || fail "could not set the watchdog in $work/stop.yaml"
start_native "$work/stop.yaml" "$work/stop"
kill -STOP $pid
set +e
wait $run; rc=$?
set -e
kill -9 $pid 2>/dev/null || true
[ $rc -eq 3 ] || fail "stopped flight: run exited $rc"
[ "$(field "$work/stop/summary.json" outcome)" = flight_unresponsive ] || fail "stopped flight: outcome"
echo "run_cli: 5 checks passed"
