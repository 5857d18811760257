#!/usr/bin/env bash
# The link's process hygiene, on live runs (issue 13):
#  1. every UDP socket of the ground and of the flight is bound to 127.0.0.1 (/proc/net/udp);
#  2. the flight inherits none of the ground's sockets or files (only the domain lock, fd 3);
#  3. kill -9 the ground: its flight (native, and emulated) dies with it, and the domain's lock
#     is free again once it has;
#  4. a PIL flight whose ground never appears exits 3 with a message.
#   link_hygiene.sh CLI SCENARIO WORKDIR
set -euo pipefail
cli=$1 scenario=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

# The socket inodes a process holds.
inodes() { for f in /proc/$1/fd/*; do readlink "$f" 2>/dev/null; done | sed -n 's/^socket:\[\([0-9]*\)\]$/\1/p' | sort -u; }
# "inode local_address" for every UDP socket on the machine (IPv4 and IPv6 tables).
udp_table() { awk 'NR > 1 { split($2, a, ":"); print $10, a[1] }' /proc/net/udp /proc/net/udp6 2>/dev/null; }

# Waits (deadline, not a fixed sleep) until the ground has a flight child; prints its pid.
flight_of() {
  local ground=$1 child=""
  for _ in $(seq 400); do
    child=$(pgrep -P "$ground" | head -1 || true)
    [ -n "$child" ] && [ -n "$(inodes "$child")" ] && break
    sleep 0.05
  done
  [ -n "$child" ] || fail "run $ground never started a flight"
  echo "$child"
}

check_live_run() {  # MODE
  local mode=$1
  "$cli" run "$scenario" --flight "$mode" --out "$work/$mode" --quiet >/dev/null 2>&1 &
  local ground=$! flight
  flight=$(flight_of $ground)
  sleep 1  # let discovery open every socket both sides will have
  local g f
  g=$(inodes $ground) f=$(inodes "$flight")
  [ -n "$g" ] || fail "$mode: the ground holds no socket"
  # 2. no socket shared between ground and flight, no open run file in the flight
  [ -z "$(comm -12 <(echo "$g") <(echo "$f"))" ] || fail "$mode: the flight inherited ground sockets"
  ls -l /proc/"$flight"/fd | grep -q flight_params && fail "$mode: flight_params.rpcy left open in the flight"
  readlink /proc/"$flight"/fd/3 | grep -q roverpil-dds-domain || fail "$mode: fd 3 is not the domain lock"
  # 1. every UDP socket of both bound to 127.0.0.1 (0100007F in /proc/net/udp)
  local table bound=0
  table=$(udp_table)
  for i in $g $f; do
    addr=$(echo "$table" | awk -v i="$i" '$1 == i { print $2 }')
    [ -z "$addr" ] && continue  # not a UDP socket
    bound=$((bound + 1))
    [ "$addr" = 0100007F ] || fail "$mode: socket $i bound to $addr, not 127.0.0.1"
  done
  [ $bound -ge 4 ] || fail "$mode: only $bound UDP sockets found"
  # 3. kill -9 the ground: the flight follows, the lock is released
  local lock
  lock=$(readlink /proc/"$flight"/fd/3)
  kill -9 $ground
  wait $ground 2>/dev/null || true
  for _ in $(seq 100); do kill -0 "$flight" 2>/dev/null || break; sleep 0.05; done
  kill -0 "$flight" 2>/dev/null && fail "$mode: the flight outlived its killed ground"
  flock -n "$lock" true || fail "$mode: the domain lock $lock is still held"
  echo "$mode: $bound UDP sockets on 127.0.0.1, no inherited descriptors, flight died with its ground"
}

check_live_run native
check_live_run emulated

# 4. A PIL flight with no ground: non-zero exit and a message, after its watchdog.
params=$work/native/flight_params.rpcy
nav=$(dirname "$cli")/../ppc/flight/app/flight-nav
set +e
err=$("$cli" emu --pil-domain 97 --pil-partition nobody --pil-watchdog 1 "$nav" "$params" 2>&1); rc=$?
set -e
[ $rc -eq 3 ] || fail "PIL flight without a ground exited $rc"
grep -q "no frame from the ground within the watchdog" <<<"$err" || fail "PIL message: $err"
echo "link_hygiene: all checks passed"
