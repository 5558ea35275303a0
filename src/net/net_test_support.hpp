#pragma once
// Test-only helpers: drive a NetworkModel the way the engine does (advance to t, then submit at t).
#include <map>
#include <memory>
#include <vector>

#include "skyweave/core/rng.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/net/network_model.hpp"

namespace skyweave::net::testing {

class Harness {
 public:
  explicit Harness(std::unique_ptr<NetworkModel> model) : model_(std::move(model)) {}

  NetworkModel& model() { return *model_; }
  void add(MavId id, const Vec3& position_ned_m) {
    NodeState s;
    s.position_ned_m = position_ned_m;
    model_->add_node(id, s);
  }
  /// Advances to `t` (collecting output), then submits a packet stamped `t`; returns its id.
  uint64_t send(SimTime t, MavId src, MavId dst, size_t bytes) {
    run_until(t);
    Packet p;
    p.id = next_id_++;
    p.src = src;
    p.dst = dst;
    p.payload = std::make_shared<const std::vector<uint8_t>>(bytes, static_cast<uint8_t>(p.id));
    p.tx_time = t;
    model_->submit(p);
    return p.id;
  }
  void run_until(SimTime t) {
    if (t < now_) return;
    model_->advance_to(t, deliveries, records);
    now_ = t;
  }
  void finish(SimTime end) {
    run_until(end);
    model_->finish(end, records);
  }
  size_t delivered(MavId src, MavId dst) const {
    size_t n = 0;
    for (const auto& d : deliveries) n += (d.src == src && d.dst == dst);
    return n;
  }

  std::vector<Delivery> deliveries;
  std::vector<PacketRecord> records;

 private:
  std::unique_ptr<NetworkModel> model_;
  SimTime now_;
  uint64_t next_id_ = 1;
};

inline SimTime ms(int64_t v) { return SimTime() + Duration::ms(v); }
inline SimTime us(int64_t v) { return SimTime() + Duration::us(v); }

}  // namespace skyweave::net::testing
