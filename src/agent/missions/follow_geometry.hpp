#pragma once
// The leader-follower mission's pieces that need no vehicle: the position beacon every MAV broadcasts, the
// follow point a follower steers to, and the leader's route (a polyline with rounded corners). The mission is
// the UB-ANC Emulator paper's "leader-follower" experiment (section "Drone emulation evaluation",
// "Extensibility": five MAVs, MAV i+1 follows 10 m behind MAV i).
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "skyweave/core/geo.hpp"
#include "skyweave/core/ids.hpp"

namespace skyweave::agent::follow {

/// The beacon, 30 bytes little-endian. Units as in MAVLink's GLOBAL_POSITION_INT (lat/lon degE7, velocity
/// cm/s), so the values pass through the flight controller's telemetry unchanged:
///   0  2  magic "LF"        2  1  version (1)          3  1  flags (bit 0 airborne, bit 1 landing)
///   4  2  sender MAV id     6  4  sequence number      10 4  lat degE7 (int32)   14 4  lon degE7 (int32)
///   18 4  alt above home, mm (int32)                   22 2  vn cm/s   24 2  ve cm/s   26 2  vd cm/s (int16)
///   28 2  age of the position fix when sent, ms (uint16, saturating)
struct Beacon {
  static constexpr size_t kBytes = 30;
  static constexpr uint8_t kVersion = 1;
  static constexpr uint8_t kFlagAirborne = 1;
  static constexpr uint8_t kFlagLanding = 2;
  MavId id = 0;
  uint32_t seq = 0;
  uint8_t flags = 0;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double rel_alt_m = 0.0;
  Vec3 velocity_ned_m_s = Vec3::Zero();
  uint16_t age_ms = 0;
  bool landing() const { return (flags & kFlagLanding) != 0; }
};

std::vector<uint8_t> encode(const Beacon& b);
/// nullopt for anything that is not a version-1 beacon of exactly kBytes (other traffic, corrupt bytes).
std::optional<Beacon> decode(std::span<const uint8_t> bytes);

/// Where a follower steers: `gap_m` behind the leader along the leader's horizontal velocity (NED, metres in
/// the follower's frame). Below `min_speed_m_s` the heading is not trusted and `last_heading` (a unit vector)
/// is kept; without one the follower keeps its bearing from the leader (it stays where it is at the gap).
struct FollowPoint {
  Vec3 position_ned_m = Vec3::Zero();
  Vec3 heading = Vec3::Zero();  // the unit heading used (horizontal)
};
FollowPoint follow_point(const Vec3& leader_ned_m, const Vec3& leader_velocity_ned_m_s, double gap_m,
                         const std::optional<Vec3>& last_heading, const Vec3& follower_ned_m,
                         double min_speed_m_s = 0.3);

/// A sequence of leader beacons turned into a follow target: where the follower should be now and how fast that
/// point moves (the guided target's velocity feed-forward).
///   Path (default): gap_m behind the leader along the path the leader flew, as its beacons traced it; on a
///     straight leg that is gap_m behind along its heading, on a turn the follower turns where the leader turned,
///     so every MAV of a chain flies the same path.
///   Heading: gap_m behind along the leader's current velocity (follow_point). On a turn the point swings out and
///     moves faster than the leader, and down a chain each follower swings out further.
class LeaderTrack {
 public:
  enum class Mode { Path, Heading };
  LeaderTrack(double gap_m, double max_speed_m_s, Mode mode = Mode::Path)
      : gap_m_(gap_m), max_speed_m_s_(max_speed_m_s), mode_(mode) {}
  /// A beacon whose position was measured at `fix_time_s` (the follower's clock). Older sequence numbers than
  /// the last one are ignored (returns false).
  bool add(const Vec3& leader_ned_m, const Vec3& leader_velocity_ned_m_s, uint32_t seq, double fix_time_s,
           const Vec3& follower_ned_m);
  bool has_fix() const { return last_.has_value(); }
  double last_fix_s() const { return last_ ? last_->time_s : 0.0; }
  /// The follow point at `now_s` (position; `heading` = the direction it moves in).
  FollowPoint target(double now_s) const;
  /// The follow point's velocity at `now_s`.
  Vec3 target_velocity_ned_m_s(double now_s) const;

 private:
  struct Fix {
    double time_s;
    uint32_t seq;
    Vec3 leader_position;
    Vec3 leader_velocity;
    FollowPoint point;  // Heading mode: the follow point at the fix
  };
  Vec3 predicted_leader(double now_s) const;
  FollowPoint along_path(double now_s) const;
  double gap_m_, max_speed_m_s_;
  Mode mode_;
  std::optional<Fix> last_;
  Vec3 point_velocity_ = Vec3::Zero();  // Heading mode
  std::vector<Vec3> trail_;              // Path mode: leader positions, oldest first, >= 0.5 m apart
  std::optional<Vec3> first_bearing_;    // Path mode: towards the leader from the follower, before any trail
};

/// The leader's route: straight legs through `corners` (NED, z ignored) joined by arcs of `turn_radius_m`
/// (smaller where a leg is too short), sampled every `step_m`. position/tangent take the distance flown.
class Route {
 public:
  Route(const std::vector<Vec3>& corners, double turn_radius_m, double step_m = 0.25);
  double length_m() const { return cumulative_m_.back(); }
  Vec3 position(double s_m) const;
  Vec3 tangent(double s_m) const;
  const std::vector<Vec3>& points() const { return points_; }

 private:
  size_t segment(double s_m) const;
  std::vector<Vec3> points_;
  std::vector<double> cumulative_m_;
};

/// Distance flown and speed `t_s` after the start of a route of `length_m` flown at `speed_m_s`, accelerating and
/// braking at `accel_m_s2` (a trapezoid; a triangle when the route is too short to reach the speed). Gentle starts
/// and stops keep a chain of followers from overshooting (each one's error adds to the next one's).
struct Progress {
  double s_m = 0.0;
  double speed_m_s = 0.0;
  bool done = false;
};
Progress route_progress(double t_s, double length_m, double speed_m_s, double accel_m_s2);

/// "N,E;N,E;..." (metres from the start) -> corners; ConfigError-free: returns the reason on bad text.
std::optional<std::vector<Vec3>> parse_route(const std::string& text, std::string& why);

}  // namespace skyweave::agent::follow
