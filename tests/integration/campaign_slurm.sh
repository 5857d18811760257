#!/usr/bin/env bash
# roverpil campaign --slurm on a real single-node cluster (issue 11): munged, slurmctld and slurmd
# started on localhost from a generated slurm.conf in a temporary folder (their own ports, state
# and munge key), a small campaign submitted as a job array with a dependent collect job, the
# array cancelled midway, the campaign resubmitted (only the missing trials go), and the result
# required byte-identical to the same campaign run locally. Daemons are stopped on exit.
#   campaign_slurm.sh CLI WORKDIR        exit 77 (skipped) only when not root
set -euo pipefail
cli=$1 work=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
if [ "$(id -u)" -ne 0 ]; then
  echo "SKIP: the single-node Slurm test starts munged, slurmctld and slurmd as root; run as root"
  exit 77
fi
for p in munged slurmctld slurmd sbatch squeue scancel scontrol sinfo; do
  command -v "$p" >/dev/null || fail "$p not installed (./roverpil setup installs slurm-wlm and munge)"
done
rm -rf "$work" && mkdir -p "$work"
# The daemons' folder is short (a munge socket path must fit in 108 bytes).
t=$(mktemp -d /tmp/rp-slurm.XXXXXX)
chmod 755 "$t"
export SLURM_CONF=$t/slurm.conf
stop() {
  scontrol shutdown >/dev/null 2>&1 || true
  for _ in $(seq 50); do
    pgrep -F "$t/slurmctld.pid" >/dev/null 2>&1 || pgrep -F "$t/slurmd.pid" >/dev/null 2>&1 || break
    sleep 0.1
  done
  for f in "$t/slurmctld.pid" "$t/slurmd.pid"; do
    [ -f "$f" ] && kill -9 "$(cat "$f")" 2>/dev/null || true
  done
  munged --stop --socket="$t/munge/socket" >/dev/null 2>&1 || true
  [ -n "${KEEP_SLURM_LOGS:-}" ] && cp -r "$t/log" "$work/slurm-logs" 2>/dev/null
  rm -rf "$t"
}
trap stop EXIT

# 1. The cluster: a munge key of our own, ports the kernel says are free, one node, 2 CPUs.
mkdir -p "$t/munge" "$t/state" "$t/spool" "$t/log"
chmod 700 "$t/munge"
head -c 1024 /dev/urandom > "$t/munge/key" && chmod 400 "$t/munge/key"
munged --force --socket="$t/munge/socket" --key-file="$t/munge/key" --pid-file="$t/munge/pid" \
  --log-file="$t/log/munged.log" --seed-file="$t/munge/seed" || fail "munged did not start"
read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
cat > "$SLURM_CONF" <<EOF
ClusterName=roverpiltest
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$t/munge/socket
CredType=cred/munge
StateSaveLocation=$t/state
SlurmdSpoolDir=$t/spool
SlurmctldPidFile=$t/slurmctld.pid
SlurmdPidFile=$t/slurmd.pid
SlurmctldLogFile=$t/log/slurmctld.log
SlurmdLogFile=$t/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
MinJobAge=600
NodeName=localhost NodeHostname=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=campaigns Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -i || fail "slurmctld did not start ($(tail -3 "$t/log/slurmctld.log"))"
slurmd -N localhost || fail "slurmd did not start"
for _ in $(seq 150); do
  sinfo -h -o %t 2>/dev/null | grep -q idle && break
  sleep 0.2
done
sinfo -h -o %t | grep -q idle || fail "the node never came up: $(sinfo 2>&1; tail -5 "$t/log/slurmd.log")"

cat > "$work/mini.yaml" <<'YAML'
version: 1
name: slurm_mini
trials: 2
goal_m: 6
seed: 8
terrain_classes:
  benign: {cfa: [0.02, 0.05], slope_deg: [0, 5]}
variants:
  baseline: {heuristic: none}
  gradient: {heuristic: gradient}
YAML
wait_for() {  # FILE SECONDS
  for _ in $(seq $(($2 * 5))); do [ -e "$1" ] && return 0; sleep 0.2; done
  return 1
}

# 2. Submit: 4 trials, one a task, on the partition named; cancel the array once one finished.
out=$("$cli" campaign "$work/mini.yaml" --out "$work/s" --slurm --partition campaigns --chunk 1) ||
  fail "submission exited $?: $out"
grep -Eq "4 trials as job array [0-9]+ \(4 tasks" <<<"$out" || fail "submission: $out"
array=$(echo "$out" | sed -E 's/.*job array ([0-9]+).*/\1/')
for _ in $(seq 300); do
  [ -n "$(ls "$work"/s/trials/*/exit_code 2>/dev/null)" ] && break
  sleep 0.2
done
[ -n "$(ls "$work"/s/trials/*/exit_code 2>/dev/null)" ] || fail "no array task finished in 60 s"
scancel "$array"
# The collect job depends on the array with afterany: it runs after the cancel.
wait_for "$work/s/campaign.json" 60 || fail "the collect job wrote no campaign.json"
python3 - "$work/s/campaign.json" <<'PY' || fail "cancelled campaign"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["complete"] is False and 1 <= j["trials_run"] < 4, (j["complete"], j["trials_run"])
PY
done_before=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['trials_run'])" \
  "$work/s/campaign.json")

# 3. Resubmitting while nothing is queued sends only the missing trials.
for _ in $(seq 100); do
  [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
  sleep 0.2
done
out=$("$cli" campaign "$work/mini.yaml" --out "$work/s" --slurm --chunk 1) ||
  fail "resubmission exited $?: $out"
missing=$((4 - done_before))
grep -Eq "$missing trials as job array" <<<"$out" || fail "resubmitted $out, expected $missing"
[ "$(wc -w < "$work/s/slurm/submit-2/tasks.txt")" -eq "$missing" ] || fail "tasks of submit-2"
# A second submission while this one is queued is refused: it would run the trials twice.
set +e
err=$("$cli" campaign "$work/mini.yaml" --out "$work/s" --slurm 2>&1 >/dev/null); rc=$?
set -e
# (the collect job waits on the array, so the submission is queued until its trials finished)
[ $rc -eq 2 ] && grep -q "still queued or running" <<<"$err" || fail "double submission: $rc $err"
wait_for "$work/s/campaign.json" 120 || fail "the second collect job wrote no campaign.json"
grep -q '"complete": true' "$work/s/campaign.json" || fail "campaign incomplete after resubmission"

# 4. The same campaign run here gives the same bytes.
"$cli" campaign "$work/mini.yaml" --out "$work/local" --jobs 2 >/dev/null 2>&1 || fail "local run"
cmp "$work/local/trials.csv" "$work/s/trials.csv" || fail "trials.csv differs from the local run"
cmp "$work/local/campaign.json" "$work/s/campaign.json" || fail "campaign.json differs"
# 5. roverpil budget --sweep --slurm: each round one array, waited for; the same sweep.json as
# the same sweep run here (a 3 m emulated drive whose planning max must stay within 4.4 s, 1.5 times
# its 200 MHz value of 2.96 s: the bracket lands between 100 and 200 MHz).
cat > "$work/sweep.yaml" <<'YAML'
version: 1
name: slurm_sweep
seed: 5
flight: emulated
terrain: flat
sequence:
  - autonav_to: {x: 3, y: 0}
expect:
  outcome: reached_goal
  budgets:
    planning: {max_s: 4.4}
YAML
sweep_args=(--clock-mhz 100:200 --clock-step-mhz 40 --share 0.1:1 --share-step 0.4)
"$cli" budget --sweep "$work/sweep.yaml" "${sweep_args[@]}" --slurm --partition campaigns \
  --out "$work/sw_slurm" > "$work/sweep_slurm.txt" 2>&1 ||
  { cat "$work/sweep_slurm.txt"; fail "sweep under Slurm exited $?"; }
grep -q "as a Slurm job array" "$work/sweep_slurm.txt" || fail "the sweep did not go through Slurm"
ls "$work"/sw_slurm/slurm/submit-*/array.sh >/dev/null 2>&1 || fail "no array script"
"$cli" budget --sweep "$work/sweep.yaml" "${sweep_args[@]}" --jobs 2 --out "$work/sw_local" \
  > /dev/null 2>&1 || fail "local sweep exited $?"
cmp "$work/sw_local/sweep.json" "$work/sw_slurm/sweep.json" || fail "sweep.json differs from the local sweep"
echo "campaign_slurm: 5 checks passed"
