#include "ns3_session.hpp"

#include <ns3/config.h>
#include <ns3/ipv4-address-generator.h>
#include <ns3/mac48-address.h>
#include <ns3/nstime.h>
#include <ns3/rng-seed-manager.h>
#include <ns3/simulator.h>

#include "skyweave/core/assert.hpp"

namespace skyweave::net_ns3 {
namespace {

// ns-3's Simulator, NodeList, attribute defaults and seed are process-global: one model at a time.
bool g_ns3_model_alive = false;

void reset_ns3_globals() {
  ns3::Simulator::Destroy();
  ns3::Config::Reset();
  ns3::Ipv4AddressGenerator::Reset();  // else a second model in the process aborts on "address collision"
  ns3::Mac48Address::ResetAllocationIndex();
}

// MRG32k3a seeds must be in [1, m2) with m2 = 4294944443.
uint32_t ns3_seed(const RngStreams& streams) {
  constexpr uint64_t kM2 = 4294944443ULL;
  return static_cast<uint32_t>(1 + streams.derive_seed("net/ns3") % (kM2 - 1));
}

}  // namespace

Ns3Session::Ns3Session(const RngStreams& streams) {
  SKYWEAVE_ASSERT(!g_ns3_model_alive, "only one ns-3 network model may exist per process at a time");
  g_ns3_model_alive = true;
  reset_ns3_globals();
  ns3::RngSeedManager::SetSeed(ns3_seed(streams));
  ns3::RngSeedManager::SetRun(1);
  SKYWEAVE_ASSERT(ns3::Simulator::Now().IsZero(), "ns-3 clock must start at t = 0");
}

Ns3Session::~Ns3Session() {
  reset_ns3_globals();
  g_ns3_model_alive = false;
}

SimTime Ns3Session::now() { return SimTime::from_ns(ns3::Simulator::Now().GetNanoSeconds()); }

void Ns3Session::advance_to(SimTime until) {
  const SimTime t0 = now();
  SKYWEAVE_ASSERT(until >= t0, "advance_to into the past");
  ns3::Simulator::Stop(ns3::NanoSeconds((until - t0).count_ns()));
  ns3::Simulator::Run();
  SKYWEAVE_ASSERT(now() == until, "ns-3 did not stop at the step boundary");
}

ns3::Vector to_ns3(const Vec3& ned_m) { return ns3::Vector(ned_m.y(), ned_m.x(), -ned_m.z()); }

void NodeBook::add(MavId id, const Vec3& position_ned_m) {
  SKYWEAVE_ASSERT(id != kBroadcastId && index_of_.count(id) == 0, "bad or duplicate MAV id");
  index_of_[id] = ids_.size();
  ids_.push_back(id);
  pos_ned_.push_back(position_ned_m);
}

size_t NodeBook::index(MavId id) const {
  auto it = index_of_.find(id);
  SKYWEAVE_ASSERT(it != index_of_.end(), "unknown MAV id");
  return it->second;
}

std::map<MavId, double> NodeBook::receivers(const net::Packet& packet) const {
  const size_t src = index(packet.src);
  const bool broadcast = packet.dst == kBroadcastId;
  std::map<MavId, double> out;
  for (size_t i = 0; i < ids_.size(); ++i)
    if (broadcast ? i != src : ids_[i] == packet.dst) out[ids_[i]] = (pos_ned_[i] - pos_ned_[src]).norm();
  return out;
}

}  // namespace skyweave::net_ns3
