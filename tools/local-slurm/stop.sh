#!/usr/bin/env bash
# Stops the Slurm that tools/local-slurm/start.sh started in $SLURM_LOCAL_DIR:
# cancels what is still queued, then slurmd, slurmctld and munged, each by
# the pid in its pid file (checked to be that daemon), SIGTERM first and
# SIGKILL after 10 s. SLURM_LOCAL_PURGE=1 also removes the folder.
set -uo pipefail

dir=${SLURM_LOCAL_DIR:-${TMPDIR:-/tmp}/ppipe-local-slurm}
here=$(cd "$(dirname "$0")" && pwd)
export SLURM_CONF="$dir/etc/slurm.conf"
say() { printf 'local-slurm: %s\n' "$*"; }
# shellcheck source=tools/local-slurm/daemons.sh
. "$here/daemons.sh"

# No job may outlive the cluster (its processes would run on unwatched).
if daemon_pid slurmctld >/dev/null; then
  jobs=$(squeue -h -t PD,R,S,CG -o %i 2>/dev/null | sed 's/_.*//' | sort -u)
  if [ -n "$jobs" ]; then
    # shellcheck disable=SC2086
    scancel $jobs 2>/dev/null || true
    for _ in $(seq 1 50); do [ -z "$(squeue -h -t PD,R,S,CG -o %i 2>/dev/null)" ] && break; sleep 0.2; done
  fi
fi

stop_daemon() {
  local name=$1 pid
  if ! pid=$(daemon_pid "$name"); then rm -f "$dir/run/$name.pid"; return 0; fi
  kill -TERM "$pid" 2>/dev/null || true
  for _ in $(seq 1 100); do daemon_pid "$name" >/dev/null || break; sleep 0.1; done
  if daemon_pid "$name" >/dev/null; then
    say "$name (pid $pid) still runs 10 s after SIGTERM: SIGKILL"
    kill -KILL "$pid" 2>/dev/null || true
    sleep 0.5
  fi
  rm -f "$dir/run/$name.pid"
}

stop_daemon slurmd
stop_daemon slurmctld
stop_daemon munged
if [ "${SLURM_LOCAL_PURGE:-0}" = 1 ]; then rm -rf "$dir"; fi
say "stopped ($dir)"
