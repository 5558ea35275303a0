// ns-3 backend throughput: 100 MAVs with OLSR at random fixed positions in a 300 m box, each broadcasting
// one 100-byte packet per second, driven in 10 ms engine ticks. Reports simulated seconds per wall second.
// Links skyweave::net_ns3 (built only when ns-3 3.37 is found, which defines SKYWEAVE_HAVE_NS3).
#ifdef SKYWEAVE_HAVE_NS3
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "skyweave/net_ns3/ns3_network_model.hpp"

namespace {

using namespace skyweave;

constexpr int kNodes = 100;
constexpr int64_t kTickMs = 10;

void BM_Ns3Olsr100Nodes(benchmark::State& state) {
  Settings settings("network");
  settings.set("routing", "olsr", "bench");
  const RngStreams streams(42);
  auto model = net_ns3::make_ns3_network_model(settings, streams);
  Rng rng = streams.derive("bench/positions");
  for (int i = 1; i <= kNodes; ++i) {
    net::NodeState s;
    s.position_ned_m = Vec3(rng.uniform(0, 300), rng.uniform(0, 300), -rng.uniform(10, 100));
    model->add_node(static_cast<MavId>(i), s);
  }
  auto payload = std::make_shared<const std::vector<uint8_t>>(100, 0x5a);
  std::vector<net::Delivery> deliveries;
  std::vector<net::PacketRecord> records;
  SimTime t;
  uint64_t next_id = 1;
  uint64_t delivered = 0;
  int64_t tick = 0;
  // one engine tick: each node sends once per second, staggered by node (node i at tick i mod 100)
  auto step = [&](bool traffic) {
    if (traffic)
      for (int i = 1; i <= kNodes; ++i)
        if (tick % 100 == i % 100)
          model->submit(net::Packet{next_id++, static_cast<MavId>(i), kBroadcastId, payload, t});
    t += Duration::ms(kTickMs);
    ++tick;
    model->advance_to(t, deliveries, records);
    delivered += deliveries.size();
    deliveries.clear();
    records.clear();
  };
  for (int k = 0; k < 500; ++k) step(false);  // 5 s OLSR warm-up, untimed
  delivered = 0;

  int64_t simulated_ticks = 0;
  for (auto _ : state) {
    for (int k = 0; k < 100; ++k) step(true);  // 1 simulated second per iteration
    simulated_ticks += 100;
  }
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(static_cast<double>(simulated_ticks) * kTickMs * 1e-3, benchmark::Counter::kIsRate);
  // broadcast deliveries per packet sent (how many of the 99 others heard it)
  state.counters["receivers_per_packet"] =
      static_cast<double>(delivered) / static_cast<double>(kNodes * simulated_ticks / 100);
}
BENCHMARK(BM_Ns3Olsr100Nodes)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(10);

}  // namespace
#endif  // SKYWEAVE_HAVE_NS3
