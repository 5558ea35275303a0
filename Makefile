# The two commands of the README. Both install what is missing, configure and build in Release, with warnings as
# errors (WERROR=OFF to turn that off) and every target: ctest never builds, so `make test` builds before it runs.
BUILD_DIR ?= build
WERROR ?= ON
JOBS ?= $(shell nproc)
SCENARIO ?= scenarios/three-mav.yaml
ARGS ?=
# ccache, when installed (scripts/install-deps installs it), makes rebuilds on a warm machine cheap. Looked up when
# a recipe runs (=, not :=), after `deps` has installed it on a fresh machine. With the base directory set to the
# checkout, builds in sibling folders with the same flags share objects: on a cold CI machine `make user-build`
# compiles nothing that `make test` compiled.
LAUNCHER = $(if $(shell command -v ccache 2>/dev/null),-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
export CCACHE_BASEDIR ?= $(CURDIR)

.PHONY: run test build deps configure bench user-build asan sanitize tsan fuzz clean

deps:
	./scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD_DIR) $(LAUNCHER) -DCMAKE_BUILD_TYPE=Release -DSKYWEAVE_WERROR=$(WERROR)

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
	cmake -S . -B $(BUILD_DIR)-user $(LAUNCHER) -DCMAKE_BUILD_TYPE=Release -DSKYWEAVE_WERROR=$(WERROR) \
	  -DSKYWEAVE_BUILD_TESTS=OFF -DSKYWEAVE_BUILD_BENCH=OFF \
	  -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON
	cmake --build $(BUILD_DIR)-user -j$(JOBS) --target skyweave
	$(BUILD_DIR)-user/bin/skyweave --version

# The agent's coroutine and MCU tests (missions cancelled mid-command, destroyed while awaiting an ack) under
# AddressSanitizer and LeakSanitizer, in a Debug build of their own: no callback may outlive its mission. A quick
# check while working on missions; CI runs make sanitize, which runs these tests too.
asan: deps
	cmake -S . -B $(BUILD_DIR)-asan $(LAUNCHER) -DCMAKE_BUILD_TYPE=Debug -DSKYWEAVE_WERROR=$(WERROR) -DSKYWEAVE_WITH_NS3=OFF \
	  -DSKYWEAVE_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS="-fsanitize=address -fno-omit-frame-pointer"
	cmake --build $(BUILD_DIR)-asan -j$(JOBS) --target skyweave_agent_tests
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 $(BUILD_DIR)-asan/src/agent/skyweave_agent_tests

# The whole test suite under AddressSanitizer (leaks included) + UndefinedBehaviorSanitizer in a build of its own,
# at -O1 so CI can afford it. Left out: the package tests (they install and build other projects) and the interop
# tests (they drive node-mavlink against the program); make test runs those. In CI since 2026-12-18 (figures in the
# README, "Sanitizers and CI").
sanitize: deps
	./scripts/install-test-deps
	cmake -S . -B $(BUILD_DIR)-san $(LAUNCHER) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DSKYWEAVE_WERROR=$(WERROR) \
	  -DSKYWEAVE_WITH_NS3=OFF -DSKYWEAVE_BUILD_BENCH=OFF \
	  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
	cmake --build $(BUILD_DIR)-san -j$(JOBS)
	cd $(BUILD_DIR)-san && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest -j$(JOBS) --output-on-failure -LE "package|interop|bench"

# ThreadSanitizer over what runs on more than one thread, in a build of its own (-O1 -g): the engine's parallel
# flight-controller phase (WorkerPool, SimulationThreads, `skyweave run --threads 2` through the program), and the
# I/O layer with the clients, peers and flight controllers its tests run on other threads or processes: every io and
# companion test (ground-station links, pacer, NCU bridge/port, external-FC links, the `skyweave agent` runtime) and
# the script tests that fly them through the program (signals, external FCs, `skyweave agent`, an external agent,
# the bridged leader-follower run). halt_on_error: the first race fails the pass. -Wno-tsan: standalone asio uses
# atomic_thread_fence, which GCC says ThreadSanitizer cannot model; skyweave drives asio from one thread only (the
# io layer is polled on the simulation's thread), and its own code uses no fences.
TSAN_TARGETS := skyweave skyweave_engine_tests skyweave_io_tests skyweave_companion_tests \
  skyweave_leader_follower_tests skyweave_test_tcp_proxy skyweave_test_tlog_check
TSAN_TESTS := ^(SimulationThreads|WorkerPool)\.|^LeaderFollowerScenario\.Bridged|^Integration\.(ThreadedRun|RunSignals|ExternalFc|Agent)|^Cli\.ExternalAgent
tsan: deps
	cmake -S . -B $(BUILD_DIR)-tsan $(LAUNCHER) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
	  -DSKYWEAVE_WERROR=$(WERROR) -DSKYWEAVE_WITH_NS3=OFF -DSKYWEAVE_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS="-fsanitize=thread -Wno-tsan"
	cmake --build $(BUILD_DIR)-tsan -j$(JOBS) --target $(TSAN_TARGETS)
	cd $(BUILD_DIR)-tsan && TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
	  ctest -j$(JOBS) --output-on-failure --no-tests=error -L '^(io|companion)$$'
	cd $(BUILD_DIR)-tsan && TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
	  ctest -j$(JOBS) --output-on-failure --no-tests=error -R '$(TSAN_TESTS)'

# libFuzzer targets (fuzz/) built with Clang under AddressSanitizer + UndefinedBehaviorSanitizer in a build of their
# own, then each run for FUZZ_SECONDS (CI: 60); scripts/fuzz prints what each ran and fails on any finding.
# -fno-sanitize=function: Clang 14 cannot assemble coroutines instrumented with it and -fsanitize-coverage
# ("Cannot represent a difference across sections"); it checks C-style calls through mistyped function pointers.
FUZZ_SECONDS ?= 60
fuzz:
	SKYWEAVE_FUZZ=1 SKYWEAVE_NO_NS3=1 SKYWEAVE_NO_TESTS=1 ./scripts/install-deps
	CC=clang-14 CXX=clang++-14 cmake -S . -B $(BUILD_DIR)-fuzz $(LAUNCHER) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSKYWEAVE_WITH_NS3=OFF \
	  -DSKYWEAVE_BUILD_TESTS=OFF -DSKYWEAVE_BUILD_BENCH=OFF -DSKYWEAVE_BUILD_FUZZERS=ON \
	  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize=function -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
	cmake --build $(BUILD_DIR)-fuzz -j$(JOBS) --target skyweave_fuzzers
	FUZZ_SECONDS=$(FUZZ_SECONDS) ./scripts/fuzz $(BUILD_DIR)-fuzz

clean:
	rm -rf $(BUILD_DIR) $(BUILD_DIR)-user $(BUILD_DIR)-asan $(BUILD_DIR)-san $(BUILD_DIR)-tsan $(BUILD_DIR)-fuzz
