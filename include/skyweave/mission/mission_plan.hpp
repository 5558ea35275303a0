#pragma once
// A mission as the MAVLink mission protocol carries it (MISSION_ITEM_INT semantics), plus what a QGroundControl
// .plan keeps beside it (geofence, rally points, planning defaults). Item 0 is home, as ArduPilot stores it.
// Pure data: no I/O here (see mission_files.hpp), no dependency on the MAVLink library beyond its header-only
// enums (skyweave/mavlink/enums.hpp: MAV_CMD, MAV_FRAME and MAV_MISSION_TYPE numbers are defined there).
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "skyweave/mavlink/enums.hpp"

namespace skyweave::mission {

/// MISSION_ITEM_INT's marker for an unset x/y (a NaN param5/param6 in float form).
inline constexpr int32_t kUnsetXy = std::numeric_limits<int32_t>::max();

/// Frames whose x/y are latitude/longitude (MAV_FRAME_GLOBAL*, incl. the _INT and terrain forms).
bool is_global_frame(uint8_t frame);
/// Frames whose x/y are metres (LOCAL_NED, LOCAL_ENU, LOCAL_OFFSET_NED, BODY_*, LOCAL_FRD/FLU).
bool is_local_frame(uint8_t frame);
/// How param5/param6 (a double) map to MISSION_ITEM_INT's int32 x/y for this frame and command:
/// 1e7 (degrees, and every command ArduPilot treats as lat/lon), 1e4 (local metres), or 1 (the few commands
/// whose x/y are plain numbers, per ArduPilot's AP_Mission::convert_MISSION_ITEM_to_MISSION_ITEM_INT).
double xy_scale(uint8_t frame, uint16_t command);

/// One mission item with MISSION_ITEM_INT semantics.
struct MissionItem {
  uint16_t seq = 0;
  uint8_t frame = mavlink::to_wire(mavlink::MavFrame::GlobalRelativeAlt);  // MAV_FRAME
  uint16_t command = mavlink::to_wire(mavlink::MavCmd::NavWaypoint);       // MAV_CMD
  uint8_t current = 0;
  uint8_t autocontinue = 1;
  float param1 = 0, param2 = 0, param3 = 0, param4 = 0;
  int32_t x = 0;  // param5: latitude degE7 (global frames), metres * 1e4 (local frames); kUnsetXy when unset
  int32_t y = 0;  // param6: longitude, same scaling
  float z = 0;    // param7: altitude in m (reference given by the frame)
  uint8_t mission_type = mavlink::to_wire(mavlink::MavMissionType::Mission);

  /// param5/param6 as doubles (degrees or metres), NaN when unset.
  double param5() const;
  double param6() const;
  /// Sets x/y from doubles with this item's xy_scale (so set frame and command first); NaN becomes kUnsetXy.
  /// False (and x/y unchanged) when the scaled value does not fit MISSION_ITEM_INT's int32.
  bool set_param5(double v);
  bool set_param6(double v);

  /// Field-wise equality in which a NaN parameter equals NaN (NaN means "unset", written as null in .plan).
  friend bool operator==(const MissionItem& a, const MissionItem& b);
};

struct LatLon {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  bool operator==(const LatLon&) const = default;
};

struct FenceCircle {
  LatLon center;
  double radius_m = 0.0;
  bool inclusion = true;
  bool operator==(const FenceCircle&) const = default;
};

struct FencePolygon {
  std::vector<LatLon> vertices;  // clockwise, as QGroundControl writes them
  bool inclusion = true;
  bool operator==(const FencePolygon&) const = default;
};

struct GeoFence {
  std::vector<FenceCircle> circles;
  std::vector<FencePolygon> polygons;
  std::optional<std::array<double, 3>> breach_return;  // lat_deg, lon_deg, alt_m (QGC "breachReturn")
  bool empty() const { return circles.empty() && polygons.empty() && !breach_return; }
  bool operator==(const GeoFence&) const = default;
};

struct RallyPoint {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_m = 0.0;  // above home
  bool operator==(const RallyPoint&) const = default;
};

/// Planning values of QGroundControl's "mission" object, kept so a read plan is written back unchanged.
struct QgcPlanSettings {
  double cruise_speed_m_s = 15.0;
  double hover_speed_m_s = 5.0;
  int firmware_type = 3;  // MAV_AUTOPILOT_ARDUPILOTMEGA
  int vehicle_type = 2;   // MAV_TYPE_QUADROTOR
  int global_plan_altitude_mode = 1;  // QGC AltitudeModeRelative
  bool operator==(const QgcPlanSettings&) const = default;
};

struct MissionPlan {
  std::vector<MissionItem> items;  // items[0] = home (NAV_WAYPOINT, frame GLOBAL, AMSL altitude)
  GeoFence fence;
  std::vector<RallyPoint> rally_points;
  QgcPlanSettings qgc;
  bool operator==(const MissionPlan&) const = default;
};

/// The home item as ArduPilot and QGroundControl store it: seq 0, NAV_WAYPOINT, frame GLOBAL, current 1.
MissionItem make_home_item(double lat_deg, double lon_deg, double alt_amsl_m);
/// A positional item (degrees, metres in `frame`'s altitude reference).
MissionItem make_item(uint16_t command, uint8_t frame, double lat_deg, double lon_deg, double alt_m,
                      std::array<float, 4> params = {0, 0, 0, 0});
/// Sets seq = index (and mission_type) for every item.
void renumber(std::vector<MissionItem>& items,
              uint8_t mission_type = mavlink::to_wire(mavlink::MavMissionType::Mission));

/// Fence and rally points as mission-protocol items (NAV_FENCE_* / NAV_RALLY_POINT), seq from 0, for an upload
/// with mission_type FENCE / RALLY. (breachReturn has no item form in ArduPilot's protocol and is not included.)
std::vector<MissionItem> fence_items(const GeoFence& fence);
std::vector<MissionItem> rally_items(const std::vector<RallyPoint>& points);

/// "NAV_WAYPOINT" etc. for the commands above and a few more; "MAV_CMD <n>" otherwise.
std::string command_name(uint16_t command);

}  // namespace skyweave::mission
