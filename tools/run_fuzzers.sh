#!/usr/bin/env bash
# Run each libFuzzer target for N seconds on a scratch copy of its seed corpus.
# A crash leaves its reproducer (crash-*) in the current folder and fails the run.
set -euo pipefail
build="$1"
seconds="${2:-60}"
root="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for pair in csv_fuzzer:csv flight_yaml_fuzzer:yaml simulate_fuzzer:scenario output_dir_fuzzer:output_dir; do
  target="${pair%%:*}"
  corpus="${pair##*:}"
  mkdir -p "$work/$corpus"
  cp "$root/tests/fuzz/corpus/$corpus/"* "$work/$corpus/"
  echo "fuzz: $target for ${seconds}s"
  "$build/tests/fuzz/$target" "$work/$corpus" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 2>&1 | grep -E "^(#|stat::|==|SUMMARY|Done)" | tail -6
  [[ ${PIPESTATUS[0]} -eq 0 ]] || { echo "fuzz: $target FAILED"; exit 1; }
done
echo "fuzz: no crash"
