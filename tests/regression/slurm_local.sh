#!/bin/bash
# slurm_local.sh DIR: starts a one-node Slurm on this machine under DIR (a
# munge key and daemon, a slurm.conf for this host, slurmctld and slurmd),
# waits until the node is idle, and prints the SLURM_CONF to export; exits 77
# with the reason where it cannot (not root, a daemon that does not start).
# `slurm_local.sh --stop DIR` stops them.
set -u
if [[ ${1:-} == --stop ]]; then
    d=$2
    [[ -f $d/slurm.conf ]] && SLURM_CONF=$d/slurm.conf scontrol shutdown > /dev/null 2>&1
    pids=()
    for p in "$d"/slurmd.pid "$d"/slurmctld.pid "$d"/munge/pid; do
        [[ -f $p ]] && pids+=("$(cat "$p")")
    done
    ((${#pids[@]})) && kill "${pids[@]}" 2> /dev/null
    # wait for them to exit (slurmctld writes its state as it goes), then force
    for _ in $(seq 50); do
        alive=0
        for pid in "${pids[@]}"; do kill -0 "$pid" 2> /dev/null && alive=1; done
        ((alive)) || break
        sleep 0.2
    done
    ((${#pids[@]})) && kill -9 "${pids[@]}" 2> /dev/null
    exit 0
fi
d=$1
skip() { echo "SKIPPED: $*" >&2; exit 77; }
((EUID == 0)) || skip "a local Slurm needs root (slurmd runs the jobs as their user)"
mkdir -p "$d"/{state,spool,log,munge}
chmod 700 "$d/munge"
mungekey -c -f -k "$d/munge/munge.key" > /dev/null 2>&1 || skip "mungekey could not make a key"
chmod 600 "$d/munge/munge.key"
munged --key-file="$d/munge/munge.key" --socket="$d/munge/sock" --pid-file="$d/munge/pid" \
    --log-file="$d/munge/log" --seed-file="$d/munge/seed" -f > /dev/null 2>&1 \
    || skip "munged did not start: $(tail -n 2 "$d/munge/log" 2> /dev/null)"
host=$(hostname -s)
port=$((20000 + RANDOM % 20000))
cpus=$(nproc)
cat > "$d/slurm.conf" << CONF
ClusterName=impact-test
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$d/munge/sock
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$d/slurm.conf
slurmctld > /dev/null 2>&1 || skip "slurmctld did not start: $(tail -n 2 "$d/log/slurmctld.log" 2> /dev/null)"
slurmd > /dev/null 2>&1 || skip "slurmd did not start: $(tail -n 2 "$d/log/slurmd.log" 2> /dev/null)"
for _ in $(seq 1 60); do
    if sinfo -h -o %t 2> /dev/null | grep -q idle; then
        echo "$SLURM_CONF"
        exit 0
    fi
    sleep 0.5
done
skip "the node did not come up idle in 30 s: $(tail -n 2 "$d/log/slurmd.log" 2> /dev/null)"
