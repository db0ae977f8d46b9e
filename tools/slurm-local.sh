#!/usr/bin/env bash
# A single-host Slurm cluster for trying sphflume's Slurm backend (and for its test): slurmctld
# and slurmd on this machine, every CPU in one partition "local", munge for authentication, no
# systemd, cgroups or accounting database (so `sacct` is not available; squeue is).
#
#   tools/slurm-local.sh install   Debian's slurmctld, slurmd, slurm-client and munge (as root)
#   tools/slurm-local.sh start     writes the configuration under $SPHFLUME_SLURM_DIR and starts
#                                  munged, slurmctld and slurmd; prints the SLURM_CONF to export
#   tools/slurm-local.sh status    whether it runs, and sinfo
#   tools/slurm-local.sh stop      stops the daemons (the configuration stays)
#   tools/slurm-local.sh env       prints `export SLURM_CONF=...` (eval "$(tools/slurm-local.sh env)")
#
# SPHFLUME_SLURM_DIR defaults to /tmp/sphflume-slurm. The daemons run as the calling user,
# which must be root here (slurmd starts jobs as their submitter). Exit codes: 0 done, 1 failed
# (the daemons' logs are named), 2 usage.
set -euo pipefail

dir="${SPHFLUME_SLURM_DIR:-/tmp/sphflume-slurm}"
conf="$dir/slurm.conf"

die() { echo "slurm-local: $*" >&2; exit 1; }

install_packages() {
  [ "$(id -u)" -eq 0 ] || die "install needs root (apt-get)"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q slurmctld slurmd slurm-client munge >/dev/null \
    || die "apt-get install slurmctld slurmd slurm-client munge failed"
  echo "slurm-local: installed $(slurmctld -V 2>/dev/null || echo slurm)"
}

write_config() {
  mkdir -p "$dir/state" "$dir/spool" "$dir/log"
  local host cpus
  host="$(hostname -s)"
  cpus="$(nproc)"
  cat >"$conf" <<EOF
# Written by tools/slurm-local.sh: one host, $cpus CPUs, no cgroups, no accounting database.
ClusterName=sphflume-local
SlurmctldHost=$host
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
AuthType=auth/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
KillWait=30
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
}

running() { pgrep -x slurmctld >/dev/null && pgrep -x slurmd >/dev/null; }

start() {
  command -v slurmctld >/dev/null || die "Slurm is not installed: run '$0 install' (as root)"
  [ "$(id -u)" -eq 0 ] || die "start needs root (slurmd runs jobs as their submitter)"
  if running; then echo "slurm-local: already running; export SLURM_CONF=$conf"; return 0; fi
  write_config
  [ -f /etc/munge/munge.key ] || /usr/sbin/mungekey -c >/dev/null 2>&1 || die "no /etc/munge/munge.key and mungekey failed"
  mkdir -p /run/munge
  chown munge:munge /run/munge 2>/dev/null || true
  pgrep -x munged >/dev/null || munged --force >/dev/null 2>&1 || die "munged did not start"
  SLURM_CONF="$conf" slurmctld || die "slurmctld did not start ($dir/log/slurmctld.log)"
  SLURM_CONF="$conf" slurmd || die "slurmd did not start ($dir/log/slurmd.log)"
  for _ in $(seq 30); do
    if SLURM_CONF="$conf" sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then
      echo "slurm-local: running ($(nproc) CPUs, partition local); export SLURM_CONF=$conf"
      return 0
    fi
    sleep 1
  done
  die "the node did not come up within 30 s ($dir/log/slurmctld.log, $dir/log/slurmd.log)"
}

stop() {
  for d in slurmd slurmctld; do pkill -x "$d" 2>/dev/null || true; done
  for _ in $(seq 20); do pgrep -x slurmd >/dev/null || pgrep -x slurmctld >/dev/null || break; sleep 0.5; done
  for d in slurmd slurmctld; do pkill -9 -x "$d" 2>/dev/null || true; done
  pkill -x munged 2>/dev/null || true
  echo "slurm-local: stopped"
}

case "${1:-}" in
  install) install_packages ;;
  start) start ;;
  stop) stop ;;
  status)
    if running; then echo "slurm-local: running"; SLURM_CONF="$conf" sinfo; else echo "slurm-local: not running"; exit 1; fi ;;
  env) echo "export SLURM_CONF=$conf" ;;
  *) echo "usage: $0 install|start|status|stop|env" >&2; exit 2 ;;
esac
