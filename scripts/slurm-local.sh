#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for running the farm recipe
# (scripts/farm-slurm.sh) for real: this host is the controller and the one compute node.
#
#   scripts/slurm-local.sh up [STATE_DIR]     start munged, slurmctld and slurmd; wait for idle
#   scripts/slurm-local.sh down [STATE_DIR]   cancel its jobs, stop exactly the daemons it started
#   scripts/slurm-local.sh env [STATE_DIR]    print the SLURM_CONF export for sbatch, squeue, ...
#
# Everything lives in STATE_DIR (default ${TMPDIR:-/tmp}/snell-slurm): slurm.conf, a private
# munge key and socket, logs, spool, the daemons' PIDs. Nothing under /etc is changed, and a
# system munged or Slurm is left alone (other ports, another socket). Needs root (slurmd starts
# jobs as their users); the Debian packages are installed when missing (apt-get: slurmctld,
# slurmd, slurm-client, munge). Clients find the cluster with SLURM_CONF=STATE_DIR/slurm.conf.
set -euo pipefail

usage() { sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
[ $# -ge 1 ] || usage
cmd=$1
state=${2:-${TMPDIR:-/tmp}/snell-slurm}
# Ports away from Slurm's defaults (6817, 6818), so that a system cluster does not clash.
ctld_port=${SLURM_LOCAL_CTLD_PORT:-16817}
slurmd_port=${SLURM_LOCAL_SLURMD_PORT:-16818}
conf=$state/slurm.conf
pids=$state/pids

die() { echo "slurm-local.sh: $*" >&2; exit 1; }

# Whether PID $2 is still daemon $1: a recorded PID reused by another process is not ours.
alive() { [ -n "$2" ] && [ "$(cat "/proc/$2/comm" 2>/dev/null)" = "$1" ]; }
pid_of() { awk -v n="$1" '$1 == n { print $2 }' "$pids"; }

# Stops the daemons listed in $pids (the ones `up` started, by PID, newest first), after
# cancelling the cluster's jobs so that no job step outlives its slurmd.
down() {
    [ -f "$pids" ] || return 0
    if [ -f "$conf" ] && alive slurmctld "$(pid_of slurmctld)"; then
        SLURM_CONF=$conf scancel --full --quiet --user="$(id -un)" 2>/dev/null || true
        for _ in $(seq 50); do
            [ -z "$(SLURM_CONF=$conf squeue -h -o %A 2>/dev/null)" ] && break
            sleep 0.2
        done
    fi
    local name pid
    tac "$pids" | while read -r name pid; do
        alive "$name" "$pid" || continue
        kill -TERM "$pid" 2>/dev/null || true
        for _ in $(seq 50); do alive "$name" "$pid" || break; sleep 0.1; done
        if alive "$name" "$pid"; then
            echo "slurm-local.sh: $name ($pid) ignored SIGTERM; killing it" >&2
            kill -KILL "$pid" 2>/dev/null || true
        fi
    done
    rm -f "$pids"
}

logs() {
    local f
    for f in munged.log slurmctld.log slurmd.log; do
        [ -f "$state/$f" ] && { echo "--- $state/$f (end)" >&2; tail -n 15 "$state/$f" >&2; }
    done
    return 0
}

install_packages() {
    command -v slurmctld >/dev/null && command -v slurmd >/dev/null && command -v sbatch >/dev/null &&
        command -v munged >/dev/null && return 0
    echo "slurm-local.sh: installing slurmctld slurmd slurm-client munge (apt-get)" >&2
    export DEBIAN_FRONTEND=noninteractive
    local pkgs=(slurmctld slurmd slurm-client munge)
    { apt-get install -y -q --no-install-recommends "${pkgs[@]}" >/dev/null 2>&1 ||
        { apt-get update -q >/dev/null 2>&1 &&
            apt-get install -y -q --no-install-recommends "${pkgs[@]}" >/dev/null 2>&1; }; } ||
        die "cannot install ${pkgs[*]} (apt-get failed); install them and run again"
}

# Starts "$@" in the background, its output to $state/$name.out, and records its PID.
start() {
    local name=$1
    shift
    "$@" >"$state/$name.out" 2>&1 </dev/null &
    echo "$name $!" >>"$pids"
}

up() {
    [ "$(id -u)" -eq 0 ] || die "must run as root: slurmd starts jobs as their users (uid $(id -u))"
    if [ -f "$pids" ]; then
        local all=1 name pid
        while read -r name pid; do alive "$name" "$pid" || all=0; done <"$pids"
        [ $all -eq 1 ] && { echo "slurm-local.sh: already up in $state" >&2; return 0; }
        down
    fi
    install_packages
    mkdir -p "$state"
    chmod 700 "$state"
    rm -rf "$state/spool" "$state/ctld" "$state"/*.log "$state"/*.out
    mkdir -p "$state/spool" "$state/ctld" "$state/munge"
    chmod 700 "$state/munge"

    # The node as slurmd sees it (CPUs, sockets, cores, RealMemory), minus its uptime.
    local node host
    node=$(slurmd -C | head -n 1 | sed -E 's/^NodeName=[^ ]+ //; s/ UpTime=.*//')
    host=$(hostname -s)
    cat >"$conf" <<EOF
# Written by scripts/slurm-local.sh: one node, this host, controller and compute node at once.
ClusterName=snell-local
SlurmctldHost=$host
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$state/munge/munge.socket
StateSaveLocation=$state/ctld
SlurmdSpoolDir=$state/spool
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/slurmctld.log
SlurmdLogFile=$state/slurmd.log
# No cgroups (containers often lack them): track job processes by parentage.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
MailProg=/bin/true
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
# Start a job as soon as a CPU is free, rather than in batches every 3 s (batch_sched_delay).
SchedulerParameters=batch_sched_delay=0
ReturnToService=2
JobRequeue=1
# A pre-empted job gets SIGTERM, then SIGKILL this many seconds later.
KillWait=10
NodeName=$host $node State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF

    : >"$pids"
    trap 'logs; down' ERR
    [ -f "$state/munge/munge.key" ] || {
        mungekey --create --keyfile="$state/munge/munge.key" 2>/dev/null ||
            { dd if=/dev/urandom of="$state/munge/munge.key" bs=1024 count=1 2>/dev/null; }
        chmod 600 "$state/munge/munge.key"
    }
    # --force: munged refuses to run as root otherwise.
    start munged munged --foreground --force \
        --socket="$state/munge/munge.socket" --key-file="$state/munge/munge.key" \
        --pid-file="$state/munge/munged.pid" --seed-file="$state/munge/munged.seed" \
        --log-file="$state/munged.log"
    for _ in $(seq 50); do [ -S "$state/munge/munge.socket" ] && break; sleep 0.1; done
    [ -S "$state/munge/munge.socket" ] || { logs; down; die "munged did not start"; }

    export SLURM_CONF=$conf
    start slurmctld slurmctld -D -f "$conf"
    start slurmd slurmd -D -f "$conf"

    local t
    for t in $(seq 120); do
        case "$(sinfo -h -n "$host" -o %T 2>/dev/null)" in
            idle) break ;;
            down* | drain* | fail*)
                # A node left down by an earlier run of the same state comes back at once.
                scontrol update nodename="$host" state=resume 2>/dev/null || true ;;
        esac
        for name in munged slurmctld slurmd; do
            alive $name "$(pid_of $name)" ||
                { logs; down; die "$name exited (its log is above)"; }
        done
        sleep 0.5
    done
    [ "$(sinfo -h -n "$host" -o %T 2>/dev/null)" = idle ] ||
        { logs; down; die "node $host not idle after 60 s: $(sinfo -h -n "$host" -o '%T %E' 2>&1)"; }
    trap - ERR
    echo "slurm-local.sh: up in $state ($host: $(sinfo -h -n "$host" -o '%c CPUs, %m MB')); export SLURM_CONF=$conf" >&2
}

case $cmd in
    up) up ;;
    down) down ;;
    env) echo "export SLURM_CONF=$conf" ;;
    *) usage ;;
esac
