#pragma once
// What the 802.11b and 802.15.4 ns-3 models share: the NetworkModel bookkeeping around one ns-3 scene
// (nodes by MAV id, positions pushed to each node's mobility model, the lock-step advance, the packet ledger
// and counters, the send delay). A radio implements build() (the scene, built at the first tick) and submit().
// Private to net_ns3 (includes ns-3).
#include <ns3/mobility-model.h>
#include <ns3/packet.h>
#include <ns3/ptr.h>

#include <algorithm>
#include <vector>

#include "ns3_attributes.hpp"
#include "ns3_config.hpp"
#include "ns3_session.hpp"
#include "packet_ledger.hpp"
#include "skyweave/core/assert.hpp"
#include "skyweave/net/network_model.hpp"
#include "wire_header.hpp"

namespace skyweave::net_ns3 {

class Ns3ModelBase : public net::NetworkModel {
 public:
  Ns3ModelBase(Ns3Config cfg, const Settings& settings, const RngStreams& streams)
      : session_(streams), cfg_(std::move(cfg)), streams_(streams) {
    apply_ns3_attributes(cfg_, settings);  // before anything ns-3 is created
  }

  std::string name() const override { return "ns3"; }

  void add_node(MavId id, const net::NodeState& initial) override {
    SKYWEAVE_ASSERT(!built_, "add_node after the first tick");
    add_checked_node(id);
    book_.add(id, initial.position_ned_m);
  }

  void update_node(MavId id, const net::NodeState& state) override {
    ensure_built();
    const size_t i = book_.index(id);
    book_.set_position(i, state.position_ned_m);
    mobility_[i]->SetPosition(to_ns3(state.position_ned_m));
  }

  void advance_to(SimTime until, std::vector<net::Delivery>& deliveries, std::vector<net::PacketRecord>& records) override {
    ensure_built();
    Ns3Session::advance_to(until);
    ledger_.expire(until, Duration::from_seconds(cfg_.loss_timeout_s));
    ledger_.take(deliveries, records);
  }

  void finish(SimTime /*end*/, std::vector<net::PacketRecord>& records) override {
    std::vector<net::Delivery> none;
    ledger_.finish();
    ledger_.take(none, records);
  }

  std::optional<net::TrafficCounters> counters(MavId id) const override {
    if (!book_.has(id) || !built_ || counters_.empty()) return std::nullopt;
    return counters_[book_.index(id)];
  }

 protected:
  /// Builds the scene for book_ (at least one node) and fills mobility_ (node index order).
  virtual void build() = 0;
  /// Radio-specific checks of a MAV id (throws ConfigError).
  virtual void add_checked_node(MavId) {}

  void ensure_built() {
    if (built_) return;
    built_ = true;
    if (book_.size() == 0) return;
    counters_.assign(book_.size(), {});
    build();
    SKYWEAVE_ASSERT(mobility_.size() == book_.size(), "build() must give every node its mobility model");
    for (size_t i = 0; i < mobility_.size(); ++i) mobility_[i]->SetPosition(to_ns3(book_.position(i)));
  }

  /// Delay from now to the packet's tx time (negative delays are not trapped by Debian's ns-3, whose asserts
  /// are off: clamped to now), plus the optional uniform jitter from stream "net/ns3/jitter"[packet id].
  int64_t send_delay_ns(const net::Packet& packet) const {
    int64_t delay_ns = std::max<int64_t>(0, (packet.tx_time - Ns3Session::now()).count_ns());
    if (cfg_.tx_jitter_s > 0)
      delay_ns += static_cast<int64_t>(streams_.derive("net/ns3/jitter", packet.id).uniform() * cfg_.tx_jitter_s * 1e9);
    return delay_ns;
  }

  /// The bytes a radio carries for a packet: skyweave's wire header, then the application bytes.
  static ns3::Ptr<ns3::Packet> wire_packet(const net::Packet& packet) {
    std::vector<uint8_t> bytes(kWireHeaderBytes + packet.size_bytes());
    encode_wire_header({packet.src, packet.id, packet.tx_time}, bytes.data());
    if (packet.size_bytes() > 0) std::copy(packet.payload->begin(), packet.payload->end(), bytes.begin() + kWireHeaderBytes);
    return ns3::Create<ns3::Packet>(bytes.data(), static_cast<uint32_t>(bytes.size()));
  }

  Ns3Session session_;  // first member: resets ns-3's globals after everything below is gone
  Ns3Config cfg_;
  RngStreams streams_;
  bool built_ = false;
  NodeBook book_;
  std::vector<ns3::Ptr<ns3::MobilityModel>> mobility_;
  std::vector<net::TrafficCounters> counters_;
  PacketLedger ledger_;
};

}  // namespace skyweave::net_ns3
