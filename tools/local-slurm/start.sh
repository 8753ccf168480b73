#!/usr/bin/env bash
# Starts a real single-node Slurm on this machine (munged, slurmctld,
# slurmd), as root, without systemd, for the Slurm tests and for trying
# `ppipe run --executor slurm` by hand. Everything the daemons write (the
# configuration, state, logs, pid files, munge key and socket) lives in
# $SLURM_LOCAL_DIR; nothing under /etc is written. Takes a few seconds.
#
#   sudo tools/local-slurm/start.sh        then: source $SLURM_LOCAL_DIR/env.sh
#   sudo tools/local-slurm/stop.sh
#
# Settings (environment): SLURM_LOCAL_DIR (default /tmp/ppipe-local-slurm),
# SLURMCTLD_PORT (6817), SLURMD_PORT (6818), SLURM_START_TIMEOUT (60 s).
# The packages come from tools/install-deps.sh.
#
# Why each setting is what it is: docs/architecture.md, "Running on a cluster".
set -euo pipefail

dir=${SLURM_LOCAL_DIR:-${TMPDIR:-/tmp}/ppipe-local-slurm}
ctld_port=${SLURMCTLD_PORT:-6817}
slurmd_port=${SLURMD_PORT:-6818}
timeout=${SLURM_START_TIMEOUT:-60}
here=$(cd "$(dirname "$0")" && pwd)

say() { printf 'local-slurm: %s\n' "$*"; }
die() { say "$*" >&2; exit 1; }

[ "$(id -u)" = 0 ] || die "needs root: slurmd runs as root, and so does slurmctld here (SlurmUser=root)"
for tool in munged mungekey slurmctld slurmd sbatch squeue sinfo scontrol; do
  command -v "$tool" >/dev/null 2>&1 ||
    die "$tool is missing: run tools/install-deps.sh (Debian: slurmctld slurmd slurm-client munge)"
done

# shellcheck source=tools/local-slurm/daemons.sh
. "$here/daemons.sh"

export SLURM_CONF="$dir/etc/slurm.conf"
munge_socket="$dir/munge/munge.socket"

wait_for_node() {
  local started=$SECONDS state=""
  while [ $((SECONDS - started)) -lt "$timeout" ]; do
    state=$(sinfo -h -o '%t' 2>/dev/null | head -1 || true)
    case "$state" in idle|mix|alloc) return 0 ;; esac
    sleep 0.2
  done
  say "the node is '$state' after ${timeout} s"
  return 1
}

if daemon_pid munged >/dev/null && daemon_pid slurmctld >/dev/null && daemon_pid slurmd >/dev/null; then
  wait_for_node || die "running, but the node is not up; see $dir/log"
  say "already running in $dir"
  exit 0
fi
for daemon in munged slurmctld slurmd; do
  if pid=$(daemon_pid "$daemon"); then
    die "$daemon of an earlier start still runs (pid $pid): run tools/local-slurm/stop.sh first"
  fi
done

mkdir -p "$dir"/{etc,run,log,state,spool,munge}
chmod 755 "$dir" "$dir/munge"  # munged refuses a socket folder others cannot enter
rm -f "$dir"/run/*.pid
[ -s "$dir/munge/munge.key" ] || mungekey --create --bits=1024 --keyfile="$dir/munge/munge.key"
chown root:root "$dir/munge/munge.key"
chmod 600 "$dir/munge/munge.key"

host=$(hostname -s)
# The node's hardware as slurmd sees it: a hand-written CPU or memory count
# that disagrees gets the node drained.
hardware=$(slurmd -C | head -1 | sed -e 's/^NodeName=[^ ]* //')

cat > "$SLURM_CONF" <<CONF
# Written by tools/local-slurm/start.sh: one node, no cgroups, no database.
ClusterName=ppipe-local
# Addresses, not names: nothing depends on DNS.
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
# Start jobs at once rather than in batches a few seconds apart.
SchedulerParameters=batch_sched_delay=0
# srun starts MPI ranks through PMIx, as on most clusters: Debian's Open
# MPI 4.1 aborts when srun starts it with the plug-in "none" ("OMPI was not
# built with SLURM's PMI support"), and takes pmix (not pmi2).
MpiDefault=pmix
# No sacct here (as on many clusters): ppipe reads squeue only.
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/log/jobcomp.txt
# Finished jobs stay listed for an hour.
MinJobAge=3600
ReturnToService=2
SlurmdTimeout=30
# A task past its time limit gets SIGTERM, and SIGKILL 2 s later.
KillWait=2
NodeName=$host NodeAddr=127.0.0.1 NodeHostname=$host $hardware State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
CONF
echo "export SLURM_CONF=$SLURM_CONF" > "$dir/env.sh"

wait_for_pid_file() {
  local i
  for i in $(seq 1 100); do daemon_pid "$1" >/dev/null && return 0; sleep 0.1; done
  return 1
}

munged --socket="$munge_socket" --key-file="$dir/munge/munge.key" \
       --pid-file="$dir/run/munged.pid" --log-file="$dir/log/munged.log" \
       --seed-file="$dir/munge/munged.seed"
wait_for_pid_file munged || die "munged did not start; see $dir/log/munged.log"
slurmctld -f "$SLURM_CONF"
wait_for_pid_file slurmctld || die "slurmctld did not start; see $dir/log/slurmctld.log"
for _ in $(seq 1 100); do scontrol ping 2>/dev/null | grep -q 'is UP' && break; sleep 0.1; done
slurmd -f "$SLURM_CONF"
wait_for_pid_file slurmd || die "slurmd did not start; see $dir/log/slurmd.log"
wait_for_node || { tail -n 20 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2 || true; die "the node never came up"; }
say "up in $dir (node $host); export SLURM_CONF=$SLURM_CONF"
