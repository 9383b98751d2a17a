# driftlab: the two commands of the README.
#   make demo   install missing packages, configure, build Release, run the main job on the
#               bundled demo flight and print where the results are
#   make test   the same set-up, then the whole test suite
BUILD ?= build
JOBS ?= 2
DEMO_FLIGHT ?= configs/heli_demo_30min.yaml
DEMO_OUT ?= out/demo

.PHONY: all deps configure build test demo bench clean

all: build

deps:
	@tools/install_deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

demo: build
	@$(BUILD)/driftlab ins $(DEMO_FLIGHT) --out $(DEMO_OUT)
	@echo "demo: results in $(DEMO_OUT)/"

bench: build
	@$(BUILD)/bench/driftlab_bench

clean:
	@rm -rf $(BUILD) out
