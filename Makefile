# driftlab: the two commands of the README.
#   make demo   install missing packages, configure, build Release, run the main job on the
#               bundled demo flight and print where the results are
#   make test   the same set-up, then the whole test suite
BUILD ?= build
JOBS ?= 2
DEMO_FLIGHT ?= configs/heli_demo_30min.yaml
DEMO_OUT ?= out/demo

FUZZ_SECONDS ?= 60
# The sanitizer run skips the slow end-to-end and Monte Carlo tests (they run in `make test`).
SANITIZE_FILTER ?= -CompareCli.*:BatchCli.Shards*:BatchCli.Resume*:*MonteCarlo*:*Nees*:*Seeds*:FactorGraphSmoother.SixtyMinuteHeli*:FactorGraphStraight.*:GnssGapsRealFlight.*:GnssLatency.*:SmootherFlightModel.Ninety*

.PHONY: all deps test-deps configure build test test-slurm test-sanitize fuzz demo bench clean

all: build

deps:
	@tools/install_deps.sh

# The tests also render report.html in a real browser (Debian's chromium).
test-deps:
	@tools/install_deps.sh --with-browser

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

test: test-deps build
	@cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

# batch shards on a real single-node Slurm cluster started on this machine (root; installs
# slurm-wlm and munge if missing): array, cancel, resubmit with --resume, merge, compare.
test-slurm: build
	@tools/slurm/ci_slurm_test.sh $(BUILD)

# AddressSanitizer + UndefinedBehaviorSanitizer on the fast tests.
test-sanitize: test-deps
	@cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDRIFTLAB_SANITIZE=ON \
	  -DDRIFTLAB_BUILD_BENCH=OFF >/dev/null
	@cmake --build build-asan -j$(JOBS)
	@tools/run_sanitized_tests.sh build-asan '$(SANITIZE_FILTER)'

# libFuzzer on the CSV readers and the flight YAML loader, FUZZ_SECONDS per target.
fuzz:
	@tools/install_deps.sh --with-fuzz
	@cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
	  -DDRIFTLAB_FUZZ=ON >/dev/null
	@cmake --build build-fuzz -j$(JOBS) --target csv_fuzzer flight_yaml_fuzzer \
	  simulate_fuzzer output_dir_fuzzer
	@tools/run_fuzzers.sh build-fuzz $(FUZZ_SECONDS)

demo: build
	@$(BUILD)/driftlab compare $(DEMO_FLIGHT) --out $(DEMO_OUT)
	@echo "demo: open $(DEMO_OUT)/report.html (table, figures); numbers in $(DEMO_OUT)/summary.json"

bench: build
	@$(BUILD)/bench/driftlab_bench

clean:
	@rm -rf $(BUILD) build-asan build-fuzz out
