// ns-3 backend speed on the shared 100-MAV workload (net_swarm.hpp: same positions, motion and 1 packet/s per
// MAV as BM_Wifi100Nodes), with OLSR (the target: >= 1x real time) and without routing. ns-3
// defaults as the wifi model's: 1 Mb/s, log-distance, preamble gate on. 5 s untimed warm-up (OLSR HELLOs).
// Links skyweave::net_ns3 (built only when ns-3 3.37 is found, which defines SKYWEAVE_HAVE_NS3).
#ifdef SKYWEAVE_HAVE_NS3
#include <benchmark/benchmark.h>

#include "net_swarm.hpp"
#include "skyweave/net_ns3/ns3_network_model.hpp"

namespace {

using namespace skyweave;

void ns3_swarm(benchmark::State& state, const char* routing) {
  Settings settings("network");
  settings.set("routing", routing, "bench");
  bench::NetSwarm swarm(net_ns3::make_ns3_network_model(settings, RngStreams(1)));
  swarm.run(state);
}

void BM_Ns3Olsr100Nodes(benchmark::State& state) { ns3_swarm(state, "olsr"); }
BENCHMARK(BM_Ns3Olsr100Nodes)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(bench::kSwarmSeconds);

void BM_Ns3NoRouting100Nodes(benchmark::State& state) { ns3_swarm(state, "none"); }
BENCHMARK(BM_Ns3NoRouting100Nodes)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(bench::kSwarmSeconds);

}  // namespace
#endif  // SKYWEAVE_HAVE_NS3
