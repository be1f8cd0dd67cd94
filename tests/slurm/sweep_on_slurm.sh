#!/usr/bin/env bash
# ctest slurm.SweepOnSlurm: `ccpilot sweep --slurm` on a real one-node Slurm
# (scripts/slurm-local.sh) gives the same sweep.csv as the same sweep run here
# with --jobs 2; a run lost afterwards is listed by --collect and brought back
# by --slurm --only-missing; a submission Slurm rejects shows sbatch's message
# and queues nothing. The cluster is stopped however the test ends. A machine
# that cannot run Slurm (not root, packages missing) fails the test.
#
#   tests/slurm/sweep_on_slurm.sh CCPILOT_BINARY
set -euo pipefail
ccpilot=$1
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
cluster_script=$source_dir/scripts/slurm-local.sh
wait_limit_s=900  # both jobs of the four runs took 10-12 s on this 2-core machine

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# Clusters of earlier runs of this test whose process is gone (killed by a timeout).
for stale in /tmp/ccpilot_slurm_test_*; do
  [ -d "$stale" ] || continue
  kill -0 "${stale##*_}" 2>/dev/null && continue
  bash "$cluster_script" stop "$stale/cluster" || true
  rm -rf "$stale"
done

work=/tmp/ccpilot_slurm_test_$$
rm -rf "$work"
mkdir -p "$work"
finish() {
  local status=$?
  bash "$cluster_script" stop "$work/cluster" || status=1
  if [ $status -eq 0 ]; then
    rm -rf "$work"
  else
    echo "test files kept in $work" >&2
  fi
  exit $status
}
trap finish EXIT

bash "$cluster_script" start "$work/cluster" ||
  fail "no one-node Slurm on this machine (see above); it needs root and the Debian packages slurm-wlm and munge (scripts/install-deps.sh)"
export SLURM_CONF=$work/cluster/slurm.conf
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
cd "$source_dir"
sweep=(sweep sumo_scenarios/highway_overtake --set j_lat_max=0.5,1 --set controller=dcc,pp)

# Submits `ccpilot sweep … --slurm ARGS`; sets $array_job and $collect_job from what it prints.
submit() {
  "$ccpilot" "${sweep[@]}" --out "$work/slurm" --slurm "$@" >"$work/submit.out" 2>&1 ||
    fail "submission failed: $(cat "$work/submit.out")"
  cat "$work/submit.out"
  array_job=$(sed -nE 's/^array job ([0-9]+):.*/\1/p' "$work/submit.out")
  collect_job=$(sed -nE 's/^collecting job ([0-9]+):.*/\1/p' "$work/submit.out")
  [ -n "$array_job" ] && [ -n "$collect_job" ] || fail "no job ids in: $(cat "$work/submit.out")"
}

# Waits (bounded) until neither job is queued or running, then wants the collector to have succeeded.
wait_for_jobs() {
  local waited=0
  while [ -n "$(squeue --noheader --jobs="$array_job,$collect_job" 2>/dev/null)" ]; do
    [ $waited -lt $wait_limit_s ] || fail "jobs $array_job,$collect_job still queued after ${wait_limit_s} s:
$(squeue --jobs="$array_job,$collect_job")"
    sleep 2
    waited=$((waited + 2))
  done
  echo "jobs $array_job,$collect_job done after ~${waited} s"
  grep -q "^ccpilot sweep: combination .* done" "$work/slurm/slurm/${array_job}_"*.out ||
    fail "no array task's stdout in $work/slurm/slurm/ says its run is done"
  scontrol show job "$collect_job" | grep -q 'JobState=COMPLETED' ||
    fail "collecting job $collect_job did not complete: $(scontrol show job "$collect_job"; cat "$work/slurm/slurm/collect-$collect_job.out")"
}

same_as_local() {
  diff "$work/local/sweep.csv" "$work/slurm/sweep.csv" >&2 || fail "sweep.csv on Slurm differs from the local one ($1)"
}

"$ccpilot" "${sweep[@]}" --out "$work/local" --jobs 2 || fail "the local sweep failed"
[ "$(grep -c ',ok,' "$work/local/sweep.csv")" -eq 4 ] || fail "the local sweep has not four ok rows: $(cat "$work/local/sweep.csv")"

submit
grep -q -- '--array=0-3,' "$work/submit.out" || fail "not one array task per combination: $(cat "$work/submit.out")"
wait_for_jobs
same_as_local "all four on Slurm"
for param in j_lat_max controller; do
  [ -s "$work/slurm/sweep_$param.png" ] || fail "the collecting job drew no sweep_$param.png"
done

# A lost run: --collect names it, --only-missing submits it alone.
rm "$work/slurm/runs/0002/summary.json"
if "$ccpilot" "${sweep[@]}" --out "$work/slurm" --collect >"$work/collect.out" 2>&1; then
  fail "--collect with a run missing exited 0"
fi
grep -q '^no result or a failed run: 2 ' "$work/collect.out" || fail "--collect did not list index 2: $(cat "$work/collect.out")"
submit --only-missing
grep -q 'submitted 1 of 4 combinations' "$work/submit.out" || fail "--only-missing did not submit one combination"
grep -q -- '--array=2,' "$work/submit.out" || fail "--only-missing did not submit index 2"
wait_for_jobs
same_as_local "after --only-missing"

# Slurm rejects an unknown partition: its message is shown and nothing stays queued.
if "$ccpilot" "${sweep[@]}" --out "$work/rejected" --slurm --slurm-opt=--partition=nosuch >"$work/rejected.out" 2>&1; then
  fail "a submission to an unknown partition exited 0"
fi
grep -q 'sbatch: error: invalid partition specified: nosuch' "$work/rejected.out" || fail "sbatch's message not shown: $(cat "$work/rejected.out")"
[ -z "$(squeue --noheader)" ] || fail "jobs left queued after a rejected submission: $(squeue)"
echo "PASS"
