// Network-model speed on the shared 100-MAV workload (net_swarm.hpp: 1 packet/s per MAV, 10 ms ticks), for
// the built-in 802.11b model and the range model. Compare BM_Wifi100Nodes/rate:1/gate:1/unicast%:0 (the
// wifi model's defaults) with BM_Ns3Olsr100Nodes in ns3_bench.cpp: same positions, motion and traffic.
// Link: skyweave::net (no other dependency).
#include <benchmark/benchmark.h>

#include "net_swarm.hpp"
#include "skyweave/net/range_model.hpp"
#include "skyweave/net/wifi_model.hpp"

namespace {

using namespace skyweave;
using namespace skyweave::net;

void BM_Wifi100Nodes(benchmark::State& state) {
  WifiConfig c;
  switch (state.range(0)) {
    case 1: c.rate = DsssRate::k1Mbps; break;
    case 2: c.rate = DsssRate::k2Mbps; break;
    case 5: c.rate = DsssRate::k5_5Mbps; break;
    default: c.rate = DsssRate::k11Mbps; break;
  }
  c.preamble_detection = state.range(1) != 0;
  bench::NetSwarm swarm(make_wifi_model(c, RngStreams(1)), state.range(2) / 100.0);
  swarm.run(state);
}
// args: rate (Mb/s), preamble detection, unicast share (%)
BENCHMARK(BM_Wifi100Nodes)->ArgNames({"rate", "gate", "unicast%"})
    ->Args({1, 1, 0})->Args({11, 1, 0})->Args({1, 0, 0})->Args({11, 0, 0})->Args({1, 1, 50})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(bench::kSwarmSeconds)->Repetitions(3);

void BM_Range100Nodes(benchmark::State& state) {
  bench::NetSwarm swarm(std::make_unique<RangeModel>(RangeConfig{}, RngStreams(1)));
  swarm.run(state);
}
BENCHMARK(BM_Range100Nodes)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(bench::kSwarmSeconds)->Repetitions(3);

}  // namespace
