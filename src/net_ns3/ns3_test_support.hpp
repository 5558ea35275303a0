#pragma once
// Helpers shared by the ns-3 model tests: settings, packets and a lock-step driver like the engine's.
#include <algorithm>
#include <initializer_list>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "skyweave/net_ns3/ns3_network_model.hpp"

namespace skyweave::net_ns3::testing {

using net::Delivery;
using net::NetworkModel;
using net::NodeState;
using net::Packet;
using net::PacketRecord;

using KeyValues = std::vector<std::pair<std::string, std::string>>;

inline Settings settings_of(const KeyValues& kv) {
  Settings s("network");
  int line = 1;
  for (const auto& [k, v] : kv) s.set(k, v, "net.yaml:" + std::to_string(line++));
  return s;
}

inline Packet packet_of(uint64_t id, MavId src, MavId dst, SimTime tx, size_t payload_bytes) {
  auto bytes = std::make_shared<std::vector<uint8_t>>(payload_bytes);
  for (size_t i = 0; i < payload_bytes; ++i) (*bytes)[i] = static_cast<uint8_t>(id + i);
  return Packet{id, src, dst, bytes, tx};
}

inline NodeState at(double north_m, double east_m, double down_m = -10.0) {
  NodeState s;
  s.position_ned_m = Vec3(north_m, east_m, down_m);
  return s;
}

/// Owns a model plus everything it has produced so far.
struct Harness {
  /// `run_dir`: where pcap: true writes (the engine passes its run folder).
  explicit Harness(const KeyValues& kv, uint64_t seed = 1, const std::string& run_dir = {})
      : streams(seed), model(make_ns3_network_model(settings_of(kv), streams, run_dir)) {}
  // a braced list would otherwise also match vector's (first, last) constructor
  Harness(std::initializer_list<std::pair<std::string, std::string>> kv, uint64_t seed = 1,
          const std::string& run_dir = {})
      : Harness(KeyValues(kv), seed, run_dir) {}

  void advance(SimTime until) {
    model->advance_to(until, deliveries, records);
    last_ = until;
  }
  /// Advances in `step` slices, as the engine does.
  void run_until(SimTime until, Duration step) {
    SimTime t = last_;
    while (t < until) {
      t = std::min(until, t + step);
      advance(t);
    }
  }
  void submit(const Packet& p) { model->submit(p); }
  size_t delivered_to(MavId dst) const {
    size_t n = 0;
    for (const auto& d : deliveries) n += d.dst == dst;
    return n;
  }

  RngStreams streams;
  std::unique_ptr<NetworkModel> model;
  std::vector<Delivery> deliveries;
  std::vector<PacketRecord> records;

 private:
  SimTime last_;
};

}  // namespace skyweave::net_ns3::testing
