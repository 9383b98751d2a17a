#!/usr/bin/env bash
# Throughput of batch sharding (issue 17's closing note): flights per hour per core for 5-minute
# and 60-minute simulated helicopter flights (100 Hz IMU, 10 Hz GNSS) with every method, through
# a Slurm job array (one flight per task) on the throw-away single-node cluster of
# local_cluster.sh (2 CPUs) and through one `batch --jobs 2`; and the overhead per array task
# (an array of tasks with nothing to do).
# Usage: tools/slurm/bench_array.sh [BUILD_DIR] [N_SHORT=4] [N_LONG=2]     (root)
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
build=${1:-build}
n_short=${2:-4}
n_long=${3:-2}
driftlab=$root/$build/driftlab
[[ -x $driftlab ]] || { echo "bench_array: $driftlab missing" >&2; exit 1; }
source tools/slurm/local_cluster.sh
cluster_install
work=$(mktemp -d /tmp/driftlab-bench.XXXXXX)
trap 'cluster_stop; rm -rf "$work"' EXIT
cluster_start "$work"
export DRIFTLAB=$driftlab
now() { date +%s.%N; }

# Scenarios: the 60-minute helicopter hour, and its first 5 minutes at the same rates.
long=$root/configs/scenarios/heli_moscow_60min.yaml
sed '/^segments:/q' "$long" >"$work/short.yaml"
cat >>"$work/short.yaml" <<'EOF'
  - {type: straight, duration_s: 120}
  - {type: turn, angle_deg: 180, rate_deg_s: 3}
  - {type: straight, duration_s: 120}
EOF
sed -i 's/^name: .*/name: heli_5min/' "$work/short.yaml"

make_set() {  # make_set TAG SCENARIO COUNT -> $work/TAG/manifest.yaml
  local tag=$1 scenario=$2 count=$3 i
  mkdir -p "$work/$tag"
  echo "flights:" >"$work/$tag/manifest.yaml"
  for ((i = 0; i < count; i++)); do
    "$driftlab" simulate "$scenario" --seed $((i + 1)) --out "$work/$tag/f$i" >/dev/null 2>&1
    sed -i "s/^name: .*/name: ${tag}_$i/" "$work/$tag/f$i/flight.yaml"
    echo "  - f$i/flight.yaml" >>"$work/$tag/manifest.yaml"
  done
  echo "methods: [kalman, kalman_rts, compensation, smoother]" >>"$work/$tag/manifest.yaml"
}

run_set() {  # run_set TAG COUNT MINUTES
  local tag=$1 count=$2 minutes=$3 t a b job
  local m=$work/$tag/manifest.yaml
  a=$(now)
  "$driftlab" batch "$m" --jobs 2 --no-figures --out "$work/$tag/batch" >"$work/$tag/batch.log" 2>&1
  b=$(now)
  local batch_s
  batch_s=$(echo "$b - $a" | bc -l)
  a=$(now)
  job=$(sbatch --parsable --array=0-$((count - 1)) -o "$work/$tag/task-%a.out" \
    tools/slurm/driftlab-array.sbatch "$m" "$work/$tag/array" "$count" --no-figures)
  cluster_wait_job "$job" 3600
  "$driftlab" merge "$work/$tag/array" --manifest "$m" >/dev/null
  b=$(now)
  local array_s flight_s
  array_s=$(echo "$b - $a" | bc -l)
  # The compute time of the flights, as the tasks logged it ("... done (12.3 s)").
  flight_s=$(cat "$work/$tag"/task-*.out | sed -n 's/.* done (\([0-9.]*\) s)$/\1/p' | paste -sd+ | bc -l)
  diff <(sed 's/,[^,]*$//' "$work/$tag/batch/results.csv") \
    <(sed 's/,[^,]*$//' "$work/$tag/array/results.csv") >/dev/null ||
    echo "bench_array: WARNING: $tag array and batch rows differ" >&2
  printf "%-8s %2d x %2d min | batch --jobs 2: %7.1f s, %6.1f flights/h/core | array (%d tasks, 2 CPUs): %7.1f s, %6.1f flights/h/core | compute in tasks %7.1f s\n" \
    "$tag" "$count" "$minutes" "$batch_s" "$(echo "$count * 3600 / $batch_s / 2" | bc -l)" \
    "$count" "$array_s" "$(echo "$count * 3600 / $array_s / 2" | bc -l)" "$flight_s"
}

make_set short "$work/short.yaml" "$n_short"
make_set long "$long" "$n_long"
run_set short "$n_short" 5
run_set long "$n_long" 60

# Overhead per task: an array of 8 tasks whose shards are empty (a one-flight manifest, shards
# 1-8 of 9) still starts a process, reads the manifest and opens the folder.
echo "flights: [short/f0/flight.yaml]" >"$work/one.yaml"
a=$(now)
job=$(sbatch --parsable --array=1-8 -o "$work/empty-%a.out" \
  tools/slurm/driftlab-array.sbatch "$work/one.yaml" "$work/empty" 9 --no-figures)
cluster_wait_job "$job" 600
b=$(now)
printf "overhead: 8 empty tasks on 2 CPUs in %.2f s: %.2f s per task per core (submit to done)\n" \
  "$(echo "$b - $a" | bc -l)" "$(echo "($b - $a) * 2 / 8" | bc -l)"
