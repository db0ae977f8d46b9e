#!/usr/bin/env bash
# Measures how the OpenMP wait policy and the thread count change a run's wall time on an idle
# machine and on one where other processes keep one or both cores busy (a shared machine, a
# cluster node given to several jobs). Used to choose sphflume's default wait policy
# (docs/performance.md, "Threads on a busy machine").
#   tools/wait-policy.sh [SPHFLUME] [SECONDS]   (defaults: build/sphflume, 0.5 s of the demo)
set -euo pipefail
bin=${1:-build/sphflume}
seconds=${2:-0.5}
work=$(mktemp -d)
busy=()
stop_busy() { for p in "${busy[@]}"; do kill "$p" 2>/dev/null || true; done; busy=(); }
trap 'stop_busy; rm -rf "$work"' EXIT
run() {  # threads, then environment settings -> wall seconds of the run
  local threads=$1 start=$EPOCHREALTIME
  shift
  env "$@" "$bin" run scenes/demo.toml --out "$work/o" --no-figures --no-frames --threads "$threads" \
    --set scene.settle_s=0 --set scene.duration_s="$seconds" >/dev/null 2>&1
  awk -v a="$start" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.2f", b - a }'
}
printf "%-14s %-8s %-32s %10s\n" "busy cores" threads "wait policy" "wall [s]"
for load in 0 1 2; do
  for ((k = 0; k < load; ++k)); do (while :; do :; done) & busy+=($!); done
  for case in "1 OMP_WAIT_POLICY=passive" "2 OMP_WAIT_POLICY=active" "2 OMP_WAIT_POLICY=passive" \
              "2 SPHFLUME_WAIT_POLICY_UNSET=1" "2 GOMP_SPINCOUNT=10000"; do
    set -- $case
    printf "%-14s %-8s %-32s %10s\n" "$load" "$1" "$2" "$(run "$1" "$2")"
  done
  stop_busy
done
