#!/usr/bin/env bash
# Slurm smoke test: starts a one-node Slurm cluster on this machine (munged, slurmctld and
# slurmd with a minimal slurm.conf for localhost; keys, state, spool and logs in a
# temporary folder; no systemd, no cgroups), submits a small Fig. 8 experiment through
# scripts/slurm/experiment.sbatch as a 2-task job array plus its dependent merge job, and
# checks that the merged JSON, CSV and plot are byte for byte those of a single-process
# run. Every daemon it started is stopped on every way out.
#
# usage (as root):  scripts/slurm-smoke.sh [MOG_BINARY]     (default: build/mog)
# Run by ctest as the test slurm_smoke. Exits 77 (skipped) when not root. Installs
# Debian's slurm-wlm and munge when missing, without starting their system services.
# env: MOG_SLURM_PORT    first port to try for slurmctld (default 46817; slurmd takes
#                        the next one)
#      MOG_SLURM_TIMEOUT seconds to wait for the jobs (default 240)
#      MOG_SLURM_KEEP=1  keep the temporary folder (logs) afterwards
set -euo pipefail

log() { echo "slurm-smoke: $*"; }
project=$(cd "$(dirname "$0")/.." && pwd)
mog=${1:-$project/build/mog}
timeout=${MOG_SLURM_TIMEOUT:-240}

if [ "$(id -u)" != 0 ]; then
  log "skipped: must run as root (it starts slurmctld, slurmd and munged)"
  exit 77
fi
[ -x "$mog" ] || { log "no mog binary at $mog"; exit 2; }
mog=$(cd "$(dirname "$mog")" && pwd)/$(basename "$mog")

# packages, without letting their maintainer scripts start system services.
missing=()
for p in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing ${missing[*]}"
  policy=/usr/sbin/policy-rc.d
  own_policy=0
  if [ ! -e "$policy" ]; then
    printf '#!/bin/sh\nexit 101\n' >"$policy"
    chmod 755 "$policy"
    own_policy=1
  fi
  export DEBIAN_FRONTEND=noninteractive
  rc=0
  { apt-get update -qq && apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null; } || rc=$?
  [ $own_policy = 0 ] || rm -f "$policy"
  [ $rc = 0 ] || { log "could not install ${missing[*]}"; exit 1; }
fi

# one smoke test at a time on a machine: the ports are the machine's.
exec 9>/tmp/mog-slurm-smoke.lock
flock -w 600 9 || { log "another slurm-smoke.sh holds /tmp/mog-slurm-smoke.lock"; exit 1; }

tmp=$(mktemp -d /tmp/mog-slurm.XXXXXX)
chmod 755 "$tmp"
export SLURM_CONF=$tmp/slurm.conf
pids=()
munge_socket=$tmp/munge/munge.socket
cluster_up=0

cleanup() {
  local rc=$?
  set +e
  if [ $cluster_up = 1 ]; then
    scancel --quiet --user=root --full 2>/dev/null
    for _ in $(seq 50); do [ -z "$(squeue -h 2>/dev/null)" ] && break; sleep 0.2; done
    scontrol shutdown >/dev/null 2>&1
  fi
  # slurmctld, slurmd: they end after the shutdown; whatever is left gets TERM, then KILL.
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$pid" 2>/dev/null && kill -TERM "$pid" 2>/dev/null
  done
  sleep 0.2
  for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null; done
  if [ -S "$munge_socket" ]; then munged --stop --socket="$munge_socket" >/dev/null 2>&1; fi
  if [ -f "$tmp/munge/munged.pid" ]; then
    local mpid
    mpid=$(cat "$tmp/munge/munged.pid")
    for _ in $(seq 50); do kill -0 "$mpid" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$mpid" 2>/dev/null && kill -KILL "$mpid" 2>/dev/null
  fi
  if [ $rc != 0 ]; then
    for f in "$tmp"/log/*.log "$tmp"/results/logs/*.out; do
      [ -f "$f" ] && { echo "---- $f (last lines)"; tail -n 15 "$f"; }
    done
  fi
  if [ "${MOG_SLURM_KEEP:-0}" = 1 ]; then log "kept $tmp"; else rm -rf "$tmp"; fi
  exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# a port is free when nothing listens on it (IPv4 or IPv6).
port_free() {
  local hex
  hex=$(printf ':%04X ' "$1")
  ! cat /proc/net/tcp /proc/net/tcp6 2>/dev/null | awk '$4 == "0A" {print $2 " "}' | grep -qi -- "$hex"
}
port=${MOG_SLURM_PORT:-46817}
for _ in $(seq 50); do
  port_free "$port" && port_free $((port + 1)) && break
  port=$((port + 2))
done
port_free "$port" && port_free $((port + 1)) || { log "no two free ports from ${MOG_SLURM_PORT:-46817} on"; exit 1; }

mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/log"
chmod 700 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
munged --force --origin=127.0.0.1 --socket="$munge_socket" --key-file="$tmp/munge/munge.key" --log-file="$tmp/log/munged.log" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed"
for _ in $(seq 50); do [ -S "$munge_socket" ] && break; sleep 0.1; done
[ -S "$munge_socket" ] || { log "munged did not start"; exit 1; }

host=$(uname -n)
host=${host%%.*}
cpus=$(nproc)
cat >"$SLURM_CONF" <<EOF
# a one-node cluster on this machine, for scripts/slurm-smoke.sh
ClusterName=mogsmoke
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
NodeName=mogsmoke NodeAddr=127.0.0.1 NodeHostname=localhost CPUs=$cpus State=UNKNOWN
PartitionName=smoke Nodes=mogsmoke Default=YES MaxTime=INFINITE State=UP
EOF
# slurmd 22.05 initialises a cgroup interface plugin whatever else is configured, and its
# default (autodetect) fails where no cgroup file system is mounted, as in a chroot.
# Naming cgroup/v1 skips the detection; with proctrack/linuxproc and task/none nothing
# ever asks it for a cgroup.
cat >"$tmp/cgroup.conf" <<EOF
CgroupPlugin=cgroup/v1
CgroupAutomount=no
EOF

start=$(date +%s)
slurmctld -D -f "$SLURM_CONF" >"$tmp/log/slurmctld.out" 2>&1 &
pids+=($!)
cluster_up=1
slurmd -D -N mogsmoke -f "$SLURM_CONF" >"$tmp/log/slurmd.out" 2>&1 &
pids+=($!)
state=""
for _ in $(seq 150); do
  state=$(sinfo -h -n mogsmoke -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || { log "the node did not come up (state '$state')"; exit 1; }
log "cluster up on ports $port and $((port + 1)) after $(($(date +%s) - start)) s"

flags=(--objects "2,5" --combinations 1 --scenes 2)
"$mog" experiment conditions "${flags[@]}" --quiet --out "$tmp/single.json" --csv "$tmp/single.csv" \
  --plot "$tmp/single.svg" >/dev/null

"$project/scripts/slurm/experiment.sbatch" -n 2 -m "$mog" "$tmp/results" conditions "${flags[@]}"
read -r array_job merge_job <"$tmp/results/logs/jobs"
deadline=$(($(date +%s) + timeout))
while [ -n "$(squeue -h -j "$array_job,$merge_job" 2>/dev/null)" ]; do
  [ "$(date +%s)" -lt "$deadline" ] || { log "jobs still queued or running after $timeout s"; squeue; exit 1; }
  sleep 0.5
done
merge_state=$(scontrol -o show job "$merge_job" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
[ "$merge_state" = COMPLETED ] || { log "merge job $merge_job ended $merge_state"; exit 1; }
for task in 0 1; do
  grep -q '"run": 2' "$tmp/results/logs/shard-$task.out" || { log "task $task did not run its 2 scenes"; exit 1; }
done

for ext in json csv svg; do
  cmp "$tmp/single.$ext" "$tmp/results/conditions.$ext" ||
    { log "the merged conditions.$ext differs from the single-process run"; exit 1; }
done
log "passed: a 2-task array and its merge job gave the single-process outputs ($(($(date +%s) - start)) s)"
