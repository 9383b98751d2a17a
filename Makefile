# driftlab: the two commands of the README.
#   make demo   install missing packages, configure, build Release, run the main job on the
#               bundled demo flight and print where the results are
#   make test   the same set-up, then the whole test suite
BUILD ?= build
JOBS ?= 2
DEMO_FLIGHT ?= configs/heli_demo_30min.yaml
DEMO_OUT ?= out/demo

.PHONY: all deps test-deps configure build test demo bench clean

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

demo: build
	@$(BUILD)/driftlab compare $(DEMO_FLIGHT) --out $(DEMO_OUT)
	@echo "demo: open $(DEMO_OUT)/report.html (table, figures); numbers in $(DEMO_OUT)/summary.json"

bench: build
	@$(BUILD)/bench/driftlab_bench

clean:
	@rm -rf $(BUILD) out
