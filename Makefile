# The two commands of the README. Both install what is missing, configure and build in Release.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
SCENARIO ?= scenarios/three-mav.yaml
ARGS ?=

.PHONY: run test build deps configure bench clean

deps:
	./scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release

build: configure
	cmake --build $(BUILD_DIR) -j$(JOBS)

run: build
	$(BUILD_DIR)/bin/skyweave run $(SCENARIO) $(ARGS)

test: build
	./scripts/install-test-deps
	cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS)

bench: build
	$(BUILD_DIR)/bench/skyweave_bench

clean:
	rm -rf $(BUILD_DIR)
