#pragma once
// The one network-model workload shared by net_bench.cpp and ns3_bench.cpp, so their speeds compare:
// 100 MAVs at random positions in a 300 m x 300 m box at 10-100 m altitude, flying straight at up to 5 m/s
// and bouncing off the box walls (the density stays the same however long it runs); each MAV broadcasts one
// 100-byte packet per second (MAV i in tick i mod 100; a share of them unicast to a random MAV if asked).
// Driven as the engine drives a model, in 10 ms ticks: advance_to, update_node for every MAV, submits.
// One benchmark iteration = one simulated second, kSwarmSeconds of them for every model (the swarm drifts, so
// deliveries per packet depend on the window); "x_real_time" = simulated seconds per wall-clock second.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "skyweave/core/rng.hpp"
#include "skyweave/net/network_model.hpp"

namespace skyweave::bench {

inline constexpr int kSwarmNodes = 100;
inline constexpr Duration kSwarmTick = Duration::ms(10);
inline constexpr int kTicksPerSecond = 100;
inline constexpr int kSwarmSeconds = 60;

class NetSwarm {
 public:
  NetSwarm(std::unique_ptr<net::NetworkModel> model, double unicast_share = 0.0)
      : model_(std::move(model)), unicast_share_(unicast_share) {
    Rng rng(2024);
    for (int i = 0; i < kSwarmNodes; ++i) {
      net::NodeState s;
      s.position_ned_m = Vec3(rng.uniform(0, kBox_m), rng.uniform(0, kBox_m), -rng.uniform(kMinAlt_m, kMaxAlt_m));
      s.velocity_ned_m_s = Vec3(rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-1, 1));
      states_.push_back(s);
      model_->add_node(static_cast<MavId>(i + 1), s);
    }
  }

  /// One engine tick; traffic off for warm-ups (e.g. OLSR's first HELLOs).
  void step(bool traffic = true) {
    now_ += kSwarmTick;
    model_->advance_to(now_, deliveries_, records_);
    delivered_ += deliveries_.size();
    recorded_ += records_.size();
    deliveries_.clear();
    records_.clear();
    for (int i = 0; i < kSwarmNodes; ++i) {
      Vec3& p = states_[i].position_ned_m;
      Vec3& v = states_[i].velocity_ned_m_s;
      p += v * kSwarmTick.seconds();
      for (int k = 0; k < 3; ++k) {
        const double lo = k == 2 ? -kMaxAlt_m : 0.0, hi = k == 2 ? -kMinAlt_m : kBox_m;
        if (p[k] < lo || p[k] > hi) {
          v[k] = -v[k];
          p[k] = std::clamp(p[k], lo, hi);
        }
      }
      model_->update_node(static_cast<MavId>(i + 1), states_[i]);
    }
    if (traffic) {
      for (int i = 0; i < kSwarmNodes; ++i) {
        if (i % kTicksPerSecond != tick_ % kTicksPerSecond) continue;
        net::Packet p;
        p.id = next_id_++;
        p.src = static_cast<MavId>(i + 1);
        p.dst = traffic_.uniform() < unicast_share_ ? static_cast<MavId>(1 + traffic_.below(kSwarmNodes)) : kBroadcastId;
        p.payload = payload_;
        p.tx_time = now_;
        model_->submit(p);
        ++sent_;
      }
    }
    ++tick_;
  }

  /// The timed loop: one simulated second per iteration, then the counters.
  void run(benchmark::State& state) {
    for (int k = 0; k < 5 * kTicksPerSecond; ++k) step(false);  // 5 s warm-up, untimed
    delivered_ = recorded_ = sent_ = 0;
    int64_t ticks = 0;
    for (auto _ : state) {
      for (int k = 0; k < kTicksPerSecond; ++k) step();
      ticks += kTicksPerSecond;
    }
    const double sim_s = static_cast<double>(ticks) * kSwarmTick.seconds();
    state.counters["x_real_time"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
    state.counters["packets_per_sim_s"] = static_cast<double>(sent_) / sim_s;
    state.counters["deliveries_per_packet"] = sent_ ? static_cast<double>(delivered_) / static_cast<double>(sent_) : 0.0;
  }

 private:
  static constexpr double kBox_m = 300.0;
  static constexpr double kMinAlt_m = 10.0, kMaxAlt_m = 100.0;

  std::unique_ptr<net::NetworkModel> model_;
  double unicast_share_;
  std::vector<net::NodeState> states_;
  std::vector<net::Delivery> deliveries_;
  std::vector<net::PacketRecord> records_;
  net::Payload payload_ = std::make_shared<const std::vector<uint8_t>>(100, 0x5a);
  Rng traffic_{7};
  SimTime now_;
  int64_t tick_ = 0;
  uint64_t next_id_ = 1;
  uint64_t delivered_ = 0, recorded_ = 0, sent_ = 0;
};

}  // namespace skyweave::bench
