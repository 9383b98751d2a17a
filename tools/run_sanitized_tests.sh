#!/usr/bin/env bash
# Run the test binaries of a sanitizer build with a gtest filter; any sanitizer report fails.
set -euo pipefail
build="$1"
filter="$2"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:halt_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
for bin in "$build/tests/driftlab_tests" "$build/tests/driftlab_solver_tests"; do
  [[ -x "$bin" ]] || continue
  echo "sanitized: $bin --gtest_filter=$filter"
  "$bin" --gtest_filter="$filter" --gtest_brief=1 || status=1
done
exit $status
