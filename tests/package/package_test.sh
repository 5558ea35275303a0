#!/usr/bin/env bash
# skyweave as a package, as a mission author uses it: install into a fresh prefix, build
# examples/out-of-tree-mission in its own folder against that prefix (CMAKE_PREFIX_PATH), fly its scenario with the
# installed skyweave, once with the scenario's `missions:` and once with --missions; check the ns3 component and
# that a program linking the exported static libraries builds.
# Usage: package_test.sh BUILD_DIR SOURCE_DIR CMAKE CXX_COMPILER HAVE_NS3(ON|OFF)
set -eu
build=$1
src=$2
cmake=$3
cxx=$4
have_ns3=$5
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix

fail() {
  echo "FAIL: $*"
  exit 1
}

"$cmake" --install "$build" --prefix "$prefix" > "$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install"; }
[ -x "$prefix/bin/skyweave" ] || fail "no bin/skyweave in the prefix"
[ -f "$prefix/include/skyweave/agent/plugin.hpp" ] && [ -f "$prefix/include/skyweave/version.hpp" ] ||
  fail "public headers (plugin.hpp, the generated version.hpp) not installed"

# the example, copied out of the source tree as an author's own project
cp -r "$src/examples/out-of-tree-mission" "$tmp/example"
rm -rf "$tmp/example/build"
configure() {  # configure SOURCE BUILD: against the prefix only
  "$cmake" -S "$1" -B "$2" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Release
}
configure "$tmp/example" "$tmp/example/build" > "$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; fail "configuring the example"; }
grep -q "^skyweave_DIR:PATH=$prefix/" "$tmp/example/build/CMakeCache.txt" || fail "the example found a skyweave outside $prefix"
"$cmake" --build "$tmp/example/build" > "$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "building the example"; }
[ -f "$tmp/example/build/libsquare_mission.so" ] || fail "no libsquare_mission.so"

# check_flight RUN_DIR: the square was flown to the end and its log lines reached events.csv
check_flight() {
  grep -q '"mission_finished": true' "$1/summary.json" || fail "$1: mission_finished is not true"
  grep -q '"outcome": "completed"' "$1/summary.json" || fail "$1: outcome is not completed"
  for line in ',1,square_start,side 10.0 m' ',1,corner_reached,4 of 4' ',1,square_done,' ',1,MISSION_END,completed'; do
    grep -qF -- "$line" "$1/events.csv" || fail "$1: no '$line' in events.csv"
  done
}

# `missions: [build/libsquare_mission.so]`, relative to the scenario; run from elsewhere to prove it
(cd "$tmp" && "$prefix/bin/skyweave" run example/square.yaml --out "$tmp/run-scenario" --quiet --no-tlog) > "$tmp/run.log" 2>&1 ||
  { cat "$tmp/run.log"; fail "skyweave run example/square.yaml"; }
check_flight "$tmp/run-scenario"

# --missions instead of the scenario's list (relative to the working directory)
grep -v '^missions:' "$tmp/example/square.yaml" > "$tmp/example/square-cli.yaml"
(cd "$tmp/example" && "$prefix/bin/skyweave" run square-cli.yaml --missions build/libsquare_mission.so \
   --out "$tmp/run-cli" --quiet --no-tlog) > "$tmp/run.log" 2>&1 || { cat "$tmp/run.log"; fail "skyweave run --missions"; }
check_flight "$tmp/run-cli"
"$prefix/bin/skyweave" list --missions "$tmp/example/build/libsquare_mission.so" | grep -qE "^  square +Take off" ||
  fail "skyweave list --missions does not show the square mission"

# component ns3: found when skyweave was built with ns-3, a clear error otherwise; unknown components fail
mkdir -p "$tmp/probe"
cat > "$tmp/probe/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(probe LANGUAGES CXX)
find_package(skyweave REQUIRED COMPONENTS ${PROBE_COMPONENT})
CMAKE
probe() { "$cmake" -S "$tmp/probe" -B "$tmp/probe/build-$1" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx" -DPROBE_COMPONENT="$1" 2>&1; }
if [ "$have_ns3" = "ON" ]; then
  out=$(probe ns3) || { echo "$out"; fail "find_package(skyweave COMPONENTS ns3) failed although skyweave has ns-3"; }
else
  out=$(probe ns3) && fail "find_package(skyweave COMPONENTS ns3) succeeded without ns-3"
  grep -q "component ns3 is not available: this skyweave was built without" <<<"$out" || { echo "$out"; fail "unclear ns3 error"; }
fi
out=$(probe warp-drive) && fail "find_package(skyweave COMPONENTS warp-drive) succeeded"
grep -q "unknown component 'warp-drive'" <<<"$out" || { echo "$out"; fail "unclear unknown-component error"; }

# the exported static libraries carry their dependencies: a program linking skyweave::engine builds and runs
mkdir -p "$tmp/consumer"
cat > "$tmp/consumer/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(consumer LANGUAGES CXX)
find_package(skyweave REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE skyweave::engine)
CMAKE
cat > "$tmp/consumer/main.cpp" <<'CPP'
#include <cstdio>
#include "skyweave/engine/scenario.hpp"
int main() {
  const auto sc = skyweave::engine::parse_scenario("name: c\nvehicles:\n  - count: 4\n", "c.yaml");
  std::printf("vehicles %zu\n", sc.vehicles.size());
}
CPP
{ configure "$tmp/consumer" "$tmp/consumer/build" && "$cmake" --build "$tmp/consumer/build"; } > "$tmp/consumer.log" 2>&1 ||
  { cat "$tmp/consumer.log"; fail "building a program against skyweave::engine"; }
[ "$("$tmp/consumer/build/consumer")" = "vehicles 4" ] || fail "the consumer program did not parse its scenario"

echo "package test passed: installed, built the example against $prefix, flew it twice"
