#!/usr/bin/env bash
# Stops the Slurm that tests/slurm/start_local_slurm.sh DIR started: slurmd, slurmctld
# and munged, each by the pid in its pid file (nothing else is signalled), then waits
# for them to go (at most 10 s each).
set -u
DIR="${1:?usage: stop_local_slurm.sh DIR}"
for daemon in slurmd slurmctld munged; do
  pidfile="$DIR/$daemon.pid"
  [ -f "$pidfile" ] || continue
  pid=$(cat "$pidfile")
  case "$pid" in '' | *[!0-9]*) continue ;; esac
  kill "$pid" 2>/dev/null || continue
  for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$pid" 2>/dev/null && kill -9 "$pid" 2>/dev/null
  rm -f "$pidfile"
done
exit 0
