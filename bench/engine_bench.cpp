// Whole-engine speed: N MAVs flying the full MAVLink path (agent MCU <-> flight controller frames,
// physics at 400 Hz, telemetry streams, range network, all outputs written). Reports simulated seconds
// per wall second ("x_real_time") and resident memory per MAV.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <malloc.h>
#include <unistd.h>

#include "skyweave/agent/builtin_missions.hpp"
#include "skyweave/engine/simulation.hpp"
#include "skyweave/net/registry.hpp"

namespace {

using namespace skyweave;

// heap bytes in use (glibc): exact, unlike RSS, which reuses pages freed by earlier benchmarks
double heap_in_use_kib() { return static_cast<double>(mallinfo2().uordblks) / 1024.0; }

engine::ScenarioConfig swarm(int n, const std::string& network) {
  std::string yaml = "name: bench\nseed: 1\nduration_s: 1e6\nstop_when_done: false\nnetwork: {model: " + network +
                     "}\nvehicles:\n  - count: " + std::to_string(n) +
                     "\n    spacing_north_m: 5\n    spacing_east_m: 5\n    columns: 32\n"
                     "    mission: takeoff-loiter-land\n    params: {altitude_m: 5, east_m: 5, loiter_s: 100000, notify: 0}\n";
  return engine::parse_scenario(yaml, "bench");
}

void BM_SwarmHover(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const unsigned threads = static_cast<unsigned>(state.range(1));
  agent::MissionRegistry missions;
  agent::register_builtin_missions(missions);
  net::NetworkRegistry networks;
  net::register_builtin_network_models(networks);
  engine::RunOptions o;
  o.out_dir = std::filesystem::temp_directory_path().string() + "/skyweave-bench-" + std::to_string(getpid());
  o.write_tlogs = false;
  o.threads = threads;
  const double before = heap_in_use_kib();
  engine::Simulation sim(swarm(n, "range"), missions, networks, o);
  // fly everyone up first so the measured part is steady flight with telemetry
  while (sim.now().seconds() < 15.0) sim.step();
  const double after_setup = heap_in_use_kib();
  double sim_s = 0;
  for (auto _ : state) {
    const SimTime start = sim.now();
    for (int i = 0; i < 400; ++i) sim.step();  // one simulated second
    sim_s += (sim.now() - start).seconds();
  }
  state.counters["x_real_time"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["mav_steps_per_s"] = benchmark::Counter(sim_s * 400.0 * n, benchmark::Counter::kIsRate);
  state.counters["KiB_per_mav"] = (after_setup - before) / n;
  state.counters["airborne"] = static_cast<double>(sim.progress().airborne);
  std::filesystem::remove_all(o.out_dir);
}
BENCHMARK(BM_SwarmHover)
    ->ArgNames({"mavs", "threads"})
    ->Args({10, 1})
    ->Args({100, 1})
    ->Args({100, 2})
    ->Args({1000, 1})
    ->Args({1000, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
