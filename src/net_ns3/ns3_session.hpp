#pragma once
// What every ns-3 scene of skyweave shares: ns-3's process-global state (one model per process, reset before
// and after), seeding from the scenario seed, the lock-step advance, the NED -> ns-3 axes, and the MAVs'
// node indices and positions. Private to net_ns3 (includes ns-3).
#include <ns3/vector.h>

#include <map>
#include <vector>

#include "skyweave/core/geo.hpp"
#include "skyweave/core/ids.hpp"
#include "skyweave/core/rng.hpp"
#include "skyweave/core/time.hpp"
#include "skyweave/net/network_model.hpp"

namespace skyweave::net_ns3 {

class Ns3Session {
 public:
  /// Resets ns-3's globals (asserting no other ns-3 model is alive) and seeds its RNG from stream "net/ns3".
  explicit Ns3Session(const RngStreams& streams);
  ~Ns3Session();
  Ns3Session(const Ns3Session&) = delete;
  Ns3Session& operator=(const Ns3Session&) = delete;

  /// Simulator::Stop(until - now) + Run(): the default (never real-time) scheduler, stopping exactly at until.
  static void advance_to(SimTime until);
  static SimTime now();
};

/// skyweave NED (north, east, down) -> ns-3 x = east, y = north, z = up.
ns3::Vector to_ns3(const Vec3& ned_m);

/// MAV id <-> ns-3 node index (add order) and the latest true positions.
class NodeBook {
 public:
  void add(MavId id, const Vec3& position_ned_m);
  size_t index(MavId id) const;  // asserts the id is known
  bool has(MavId id) const { return index_of_.count(id) != 0; }
  size_t size() const { return ids_.size(); }
  MavId id(size_t index) const { return ids_[index]; }
  const std::vector<MavId>& ids() const { return ids_; }
  const Vec3& position(size_t index) const { return pos_ned_[index]; }
  void set_position(size_t index, const Vec3& ned_m) { pos_ned_[index] = ned_m; }
  /// Intended receivers of a packet from a known sender -> 3-D distance now (every other MAV for a broadcast).
  std::map<MavId, double> receivers(const net::Packet& packet) const;

 private:
  std::vector<MavId> ids_;
  std::map<MavId, size_t> index_of_;
  std::vector<Vec3> pos_ned_;
};

}  // namespace skyweave::net_ns3
