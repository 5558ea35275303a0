# The two commands of the README. Both install what is missing, configure and build in Release, with warnings as
# errors (WERROR=OFF to turn that off) and every target: ctest never builds, so `make test` builds before it runs.
BUILD_DIR ?= build
WERROR ?= ON
JOBS ?= $(shell nproc)
SCENARIO ?= scenarios/three-mav.yaml
ARGS ?=

.PHONY: run test build deps configure bench user-build clean

deps:
	./scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DSKYWEAVE_WERROR=$(WERROR)

build: configure
	cmake --build $(BUILD_DIR) -j$(JOBS)

run: build
	$(BUILD_DIR)/bin/skyweave run $(SCENARIO) $(ARGS)

test: build
	./scripts/install-test-deps
	cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS)

bench: build
	$(BUILD_DIR)/bench/skyweave_bench

# The program alone, as a user builds it: no tests, no benchmarks, and GTest / Google Benchmark hidden from CMake,
# so CI notices when the binary starts to need either.
user-build: deps
	cmake -S . -B $(BUILD_DIR)-user -DCMAKE_BUILD_TYPE=Release -DSKYWEAVE_WERROR=$(WERROR) \
	  -DSKYWEAVE_BUILD_TESTS=OFF -DSKYWEAVE_BUILD_BENCH=OFF \
	  -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON
	cmake --build $(BUILD_DIR)-user -j$(JOBS) --target skyweave
	$(BUILD_DIR)-user/bin/skyweave --version

clean:
	rm -rf $(BUILD_DIR) $(BUILD_DIR)-user
