# The two commands of the README. Both install what is missing, configure and build in Release, with warnings as
# errors (WERROR=OFF to turn that off) and every target: ctest never builds, so `make test` builds before it runs.
BUILD_DIR ?= build
WERROR ?= ON
JOBS ?= $(shell nproc)
SCENARIO ?= scenarios/three-mav.yaml
ARGS ?=

.PHONY: run test build deps configure bench user-build asan sanitize fuzz clean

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

# The agent's coroutine and MCU tests (missions cancelled mid-command, destroyed while awaiting an ack) under
# AddressSanitizer and LeakSanitizer, in a Debug build of their own: no callback may outlive its mission.
asan: deps
	cmake -S . -B $(BUILD_DIR)-asan -DCMAKE_BUILD_TYPE=Debug -DSKYWEAVE_WERROR=$(WERROR) -DSKYWEAVE_WITH_NS3=OFF \
	  -DSKYWEAVE_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS="-fsanitize=address -fno-omit-frame-pointer"
	cmake --build $(BUILD_DIR)-asan -j$(JOBS) --target skyweave_agent_tests
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 $(BUILD_DIR)-asan/src/agent/skyweave_agent_tests

# The whole test suite under AddressSanitizer (leaks included) + UndefinedBehaviorSanitizer in a build of its own,
# at -O1 so CI can afford it. Left out: the package tests (they install and build other projects) and the interop
# tests (they drive node-mavlink against the program); make test runs those.
sanitize: deps
	./scripts/install-test-deps
	cmake -S . -B $(BUILD_DIR)-san -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DSKYWEAVE_WERROR=$(WERROR) \
	  -DSKYWEAVE_WITH_NS3=OFF -DSKYWEAVE_BUILD_BENCH=OFF \
	  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
	cmake --build $(BUILD_DIR)-san -j$(JOBS)
	cd $(BUILD_DIR)-san && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest -j$(JOBS) --output-on-failure -LE "package|interop"

# libFuzzer targets (fuzz/) built with Clang under AddressSanitizer + UndefinedBehaviorSanitizer in a build of their
# own, then each run for FUZZ_SECONDS (CI: 60); scripts/fuzz prints what each ran and fails on any finding.
# -fno-sanitize=function: Clang 14 cannot assemble coroutines instrumented with it and -fsanitize-coverage
# ("Cannot represent a difference across sections"); it checks C-style calls through mistyped function pointers.
FUZZ_SECONDS ?= 60
fuzz:
	SKYWEAVE_FUZZ=1 SKYWEAVE_NO_NS3=1 SKYWEAVE_NO_TESTS=1 ./scripts/install-deps
	CC=clang-14 CXX=clang++-14 cmake -S . -B $(BUILD_DIR)-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSKYWEAVE_WITH_NS3=OFF \
	  -DSKYWEAVE_BUILD_TESTS=OFF -DSKYWEAVE_BUILD_BENCH=OFF -DSKYWEAVE_BUILD_FUZZERS=ON \
	  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize=function -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
	cmake --build $(BUILD_DIR)-fuzz -j$(JOBS) --target skyweave_fuzzers
	FUZZ_SECONDS=$(FUZZ_SECONDS) ./scripts/fuzz $(BUILD_DIR)-fuzz

clean:
	rm -rf $(BUILD_DIR) $(BUILD_DIR)-user $(BUILD_DIR)-asan $(BUILD_DIR)-san $(BUILD_DIR)-fuzz
