// Network-model throughput: a 100-node swarm on the built-in 802.11b model, each MAV sending one packet per second
// (staggered over the second), random positions in a 200 m box, driven like the engine does (10 ms ticks:
// advance_to, update_node for every MAV, submits). Reports simulated seconds per wall-clock second.
// Link: skyweave::net (no other dependency).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "skyweave/core/rng.hpp"
#include "skyweave/net/range_model.hpp"
#include "skyweave/net/wifi_model.hpp"

namespace {

using namespace skyweave;
using namespace skyweave::net;

constexpr int kNodes = 100;
constexpr double kBox_m = 200.0;
constexpr Duration kTick = Duration::ms(10);
constexpr int kTicksPerSecond = 100;

struct Swarm {
  std::unique_ptr<NetworkModel> model;
  std::vector<NodeState> states;
  std::vector<int> send_tick;  // tick within each second at which a MAV sends
  SimTime now;
  uint64_t next_id = 1;
  int tick = 0;
  size_t deliveries = 0, records = 0;
  std::vector<Delivery> d;
  std::vector<PacketRecord> r;
  Payload payload = std::make_shared<const std::vector<uint8_t>>(200, 0x5a);
  double unicast_share = 0.0;
  Rng traffic{7};

  Swarm(std::unique_ptr<NetworkModel> m, double unicast) : model(std::move(m)), unicast_share(unicast) {
    Rng rng(2024);
    for (int i = 0; i < kNodes; ++i) {
      NodeState s;
      s.position_ned_m = Vec3(rng.uniform(0, kBox_m), rng.uniform(0, kBox_m), -rng.uniform(0, kBox_m));
      s.velocity_ned_m_s = Vec3(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-1, 1));
      states.push_back(s);
      send_tick.push_back(static_cast<int>(rng.below(kTicksPerSecond)));
      model->add_node(static_cast<MavId>(i + 1), s);
    }
  }

  void step() {
    now += kTick;
    model->advance_to(now, d, r);
    deliveries += d.size();
    records += r.size();
    d.clear();
    r.clear();
    for (int i = 0; i < kNodes; ++i) {
      // fly straight, bouncing off the walls of the box, so the density stays the same however long it runs
      Vec3& p = states[i].position_ned_m;
      Vec3& v = states[i].velocity_ned_m_s;
      p += v * kTick.seconds();
      for (int k = 0; k < 3; ++k) {
        const double lo = k == 2 ? -kBox_m : 0.0, hi = k == 2 ? 0.0 : kBox_m;
        if (p[k] < lo || p[k] > hi) {
          v[k] = -v[k];
          p[k] = std::clamp(p[k], lo, hi);
        }
      }
      model->update_node(static_cast<MavId>(i + 1), states[i]);
    }
    for (int i = 0; i < kNodes; ++i) {
      if (send_tick[i] != tick % kTicksPerSecond) continue;
      Packet p;
      p.id = next_id++;
      p.src = static_cast<MavId>(i + 1);
      p.dst = traffic.uniform() < unicast_share ? static_cast<MavId>(1 + traffic.below(kNodes)) : kBroadcastId;
      p.payload = payload;
      p.tx_time = now;
      model->submit(p);
    }
    ++tick;
  }
};

void run(benchmark::State& state, Swarm& swarm) {
  int64_t sim_ticks = 0;
  for (auto _ : state) {
    // one simulated second per iteration
    for (int i = 0; i < kTicksPerSecond; ++i) swarm.step();
    sim_ticks += kTicksPerSecond;
  }
  const double sim_s = static_cast<double>(sim_ticks) * kTick.seconds();
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["deliveries_per_sim_s"] = static_cast<double>(swarm.deliveries) / sim_s;
  state.counters["records_per_sim_s"] = static_cast<double>(swarm.records) / sim_s;
}

void BM_Wifi100Nodes(benchmark::State& state) {
  WifiConfig c;
  switch (state.range(0)) {
    case 1: c.rate = DsssRate::k1Mbps; break;
    case 2: c.rate = DsssRate::k2Mbps; break;
    case 5: c.rate = DsssRate::k5_5Mbps; break;
    default: c.rate = DsssRate::k11Mbps; break;
  }
  c.preamble_detection = state.range(1) != 0;
  Swarm swarm(make_wifi_model(c, RngStreams(1)), state.range(2) / 100.0);
  run(state, swarm);
}
// args: rate (Mb/s), preamble detection, unicast share (%)
BENCHMARK(BM_Wifi100Nodes)->ArgNames({"rate", "gate", "unicast%"})
    ->Args({11, 1, 0})->Args({1, 1, 0})->Args({11, 0, 0})->Args({1, 0, 0})->Args({11, 1, 50})
    ->Unit(benchmark::kMillisecond);

void BM_Range100Nodes(benchmark::State& state) {
  Swarm swarm(std::make_unique<RangeModel>(RangeConfig{}, RngStreams(1)), 0.0);
  run(state, swarm);
}
BENCHMARK(BM_Range100Nodes)->Unit(benchmark::kMillisecond);

}  // namespace
