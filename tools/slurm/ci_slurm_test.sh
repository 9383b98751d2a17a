#!/usr/bin/env bash
# The Slurm test of issue 17 on a real, single-node Slurm cluster on this machine:
#   install slurm-wlm and munge if missing, start munged, slurmctld and slurmd (localhost, 2 CPUs,
#   no cgroups, no systemd) with fresh state under a temporary folder, submit
#   tools/slurm/driftlab-array.sbatch as an array over a manifest of generated short flights,
#   cancel one task mid-run, check that merge refuses the incomplete folder, resubmit that task
#   (it resumes: only its unfinished flight runs), merge, and compare results.csv with a
#   single-machine `driftlab batch --jobs 2` (identical except wall_s).
# The daemons and any job still running are stopped on exit, also on failure.
# Usage: tools/slurm/ci_slurm_test.sh [BUILD_DIR]      (KEEP=1 keeps the work folder)
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
build=${1:-build}
driftlab=$root/$build/driftlab
[[ -x $driftlab ]] || { echo "ci_slurm: $driftlab missing (make build first)" >&2; exit 1; }
t0=$(date +%s)
say() { echo "ci_slurm: [$(($(date +%s) - t0)) s] $*" >&2; }
fail() { say "FAILED: $*"; exit 1; }

source tools/slurm/local_cluster.sh
cluster_install

# --- a fresh cluster under $work ---
work=$(mktemp -d /tmp/driftlab-slurm.XXXXXX)
cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  cluster_stop
  [[ $rc -eq 0 ]] || cluster_dump_logs
  if [[ ${KEEP:-0} == 1 ]]; then say "kept $work"; else rm -rf "$work"; fi
  say "cluster stopped; $([[ $rc -eq 0 ]] && echo passed || echo "failed (exit $rc)")"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
cluster_start "$work" || fail "the cluster did not start"
mkdir -p "$work/flights"

# --- the flights: 6 generated short flights (15 minutes, 100 Hz IMU, every method: about 1 s
# each, long enough to cancel a task while its second flight runs) ---
cat >"$work/flights/scenario.yaml" <<'EOF'
name: slurm_ci
start: {lat_deg: 55.75, lon_deg: 37.62, h_m: 600.0, speed_mps: 50.0}
imu: {rate_hz: 100, gyro_drift_deg_per_h: [2.0, -1.5, 1.0], arw_deg_per_sqrt_h: 0.005}
gnss: {rate_hz: 10, sigma_v_mps: 0.05}
segments:
  - {type: straight, duration_s: 420}
  - {type: turn, angle_deg: 180, rate_deg_s: 3}
  - {type: straight, duration_s: 420}
EOF
n_flights=6
n_shards=3
: >"$work/manifest.yaml"
echo "flights:" >>"$work/manifest.yaml"
for i in $(seq 0 $((n_flights - 1))); do
  "$driftlab" simulate "$work/flights/scenario.yaml" --seed $((i + 1)) \
    --out "$work/flights/f$i" >/dev/null 2>&1 || fail "simulate f$i"
  sed -i "s/^name: slurm_ci$/name: flight$i/" "$work/flights/f$i/flight.yaml"
  echo "  - flights/f$i/flight.yaml" >>"$work/manifest.yaml"
done
echo "methods: [kalman, kalman_rts, compensation, smoother]" >>"$work/manifest.yaml"
say "$n_flights flights generated"

wait_job() { cluster_wait_job "$1" 300 || fail "job $1 did not finish"; }

# --- the array; cancel task 1 once one of its two flights is complete ---
out=$work/out
export DRIFTLAB=$driftlab
job=$(sbatch --parsable --array=0-$((n_shards - 1)) -o "$work/log/task-%A_%a.out" \
  tools/slurm/driftlab-array.sbatch "$work/manifest.yaml" "$out" "$n_shards" --no-figures)
say "submitted array job $job (tasks 0-$((n_shards - 1)))"
# Task 1 runs flight1, then flight4 (i mod 3 == 1).
cancelled=0
for _ in $(seq 1 1200); do
  if [[ -f $out/flight1/rows.csv && ! -f $out/flight4/rows.csv ]] &&
    compgen -G "$out/flight4.tmp-*" >/dev/null; then
    scancel "${job}_1"
    cancelled=1
    break
  fi
  [[ -f $out/flight4/rows.csv ]] && break
  sleep 0.05
done
[[ $cancelled -eq 1 ]] || fail "task 1 finished before it could be cancelled mid-run"
say "cancelled task ${job}_1 while flight4 was running"
wait_job "$job"
grep -q "batch \[shard 1/3\]: \[1/2\] flight1 done" "$work/log/task-${job}_1.out" ||
  fail "task 1 did not finish flight1 before the cancel"
if grep -q "flight4 done" "$work/log/task-${job}_1.out"; then fail "flight4 finished anyway"; fi
for t in 0 2; do
  grep -q "2 flights run" "$work/log/task-${job}_$t.out" || fail "task $t did not run its flights"
done

# merge refuses: flight4 is missing (its half-written folder, if any, never counts).
set +e
"$driftlab" merge "$out" --manifest "$work/manifest.yaml" >"$work/log/merge1.out" 2>&1
rc=$?
set -e
[[ $rc -eq 2 ]] || fail "merge of the incomplete folder exited $rc, expected 2"
grep -q "missing (1): flight4" "$work/log/merge1.out" || fail "merge did not name flight4"
[[ ! -e $out/results.csv ]] || fail "a refused merge wrote results.csv"
say "merge refused the incomplete folder (exit 2, flight4 missing)"

# --- resubmit the cancelled task: it resumes ---
job2=$(sbatch --parsable --array=1 -o "$work/log/task-%A_%a.out" \
  tools/slurm/driftlab-array.sbatch "$work/manifest.yaml" "$out" "$n_shards" --no-figures)
wait_job "$job2"
log2=$work/log/task-${job2}_1.out
grep -q "2 of 6 flights in this run: 1 already complete (skipped), 1 to run" "$log2" ||
  fail "the resubmitted task did not skip flight1"
grep -q "\[1/1\] flight4 done" "$log2" || fail "the resubmitted task did not run flight4"
say "resubmitted task 1 ($job2): 1 flight skipped, flight4 redone"

"$driftlab" merge "$out" --manifest "$work/manifest.yaml" >"$work/log/merge2.out" 2>&1 ||
  fail "merge after the resubmission"

# --- the single-machine batch gives the same rows (except wall_s) ---
"$driftlab" batch "$work/manifest.yaml" --jobs 2 --no-figures --out "$work/single" \
  >"$work/log/single.out" 2>&1 || fail "single-machine batch"
strip() { sed 's/,[^,]*$//' "$1"; }
if ! diff <(strip "$out/results.csv") <(strip "$work/single/results.csv") >"$work/log/diff.out"; then
  fail "array and single-machine results differ: $(head -c 2000 "$work/log/diff.out")"
fi
rows=$(($(wc -l <"$out/results.csv") - 1))
[[ $rows -eq $((n_flights * 4)) ]] || fail "results.csv has $rows rows, expected $((n_flights * 4))"
say "array + resume + merge == single-machine batch ($rows rows, identical except wall_s)"
