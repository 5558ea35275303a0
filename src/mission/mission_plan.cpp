#include "skyweave/mission/mission_plan.hpp"

#include <cmath>

namespace skyweave::mission {

using mavlink::MavCmd;
using mavlink::MavFrame;

bool is_global_frame(uint8_t frame) {
  switch (static_cast<MavFrame>(frame)) {
    case MavFrame::Global:
    case MavFrame::GlobalRelativeAlt:
    case MavFrame::GlobalInt:
    case MavFrame::GlobalRelativeAltInt:
    case MavFrame::GlobalTerrainAlt:
    case MavFrame::GlobalTerrainAltInt:
      return true;
    default:
      return false;
  }
}

bool is_local_frame(uint8_t frame) {
  switch (static_cast<MavFrame>(frame)) {
    case MavFrame::LocalNed: case MavFrame::LocalEnu: case MavFrame::LocalOffsetNed: case MavFrame::BodyNed:
    case MavFrame::BodyOffsetNed: case MavFrame::BodyFrd: case MavFrame::LocalFrd: case MavFrame::LocalFlu:
      return true;
    default:
      return false;
  }
}

double xy_scale(uint8_t frame, uint16_t command) {
  // commands whose param5/param6 are not positions: sent unscaled
  switch (static_cast<MavCmd>(command)) {
    case MavCmd::DoDigicamConfigure:
    case MavCmd::DoDigicamControl:
    case MavCmd::DoGimbalManagerPitchyaw:
    case MavCmd::NavAttitudeTime:
      return 1.0;
    default:
      return is_local_frame(frame) ? 1e4 : 1e7;
  }
}

namespace {

using mavlink::to_wire;
using mavlink::MavMissionType;

double xy_to_double(int32_t v, double scale) {
  if (v == kUnsetXy) return std::nan("");
  return static_cast<double>(v) / scale;
}

bool double_to_xy(double v, double scale, int32_t& out) {
  if (std::isnan(v)) {
    out = kUnsetXy;
    return true;
  }
  const double r = std::round(v * scale);
  // kUnsetXy itself is reserved for "unset"
  if (!(r >= static_cast<double>(INT32_MIN) && r < static_cast<double>(INT32_MAX))) return false;
  out = static_cast<int32_t>(r);
  return true;
}

bool same_float(float a, float b) { return a == b || (std::isnan(a) && std::isnan(b)); }

}  // namespace

double MissionItem::param5() const { return xy_to_double(x, xy_scale(frame, command)); }
double MissionItem::param6() const { return xy_to_double(y, xy_scale(frame, command)); }
bool MissionItem::set_param5(double v) { return double_to_xy(v, xy_scale(frame, command), x); }
bool MissionItem::set_param6(double v) { return double_to_xy(v, xy_scale(frame, command), y); }

bool operator==(const MissionItem& a, const MissionItem& b) {
  return a.seq == b.seq && a.frame == b.frame && a.command == b.command && a.current == b.current &&
         a.autocontinue == b.autocontinue && same_float(a.param1, b.param1) && same_float(a.param2, b.param2) &&
         same_float(a.param3, b.param3) && same_float(a.param4, b.param4) && a.x == b.x && a.y == b.y &&
         same_float(a.z, b.z) && a.mission_type == b.mission_type;
}

MissionItem make_home_item(double lat_deg, double lon_deg, double alt_amsl_m) {
  MissionItem home = make_item(to_wire(MavCmd::NavWaypoint), to_wire(MavFrame::Global), lat_deg, lon_deg, alt_amsl_m);
  home.seq = 0;
  home.current = 1;
  return home;
}

MissionItem make_item(uint16_t command, uint8_t frame, double lat_deg, double lon_deg, double alt_m,
                      std::array<float, 4> params) {
  MissionItem it;
  it.command = command;
  it.frame = frame;
  it.param1 = params[0];
  it.param2 = params[1];
  it.param3 = params[2];
  it.param4 = params[3];
  it.set_param5(lat_deg);
  it.set_param6(lon_deg);
  it.z = static_cast<float>(alt_m);
  return it;
}

void renumber(std::vector<MissionItem>& items, uint8_t mission_type) {
  for (size_t i = 0; i < items.size(); ++i) {
    items[i].seq = static_cast<uint16_t>(i);
    items[i].mission_type = mission_type;
  }
}

std::vector<MissionItem> fence_items(const GeoFence& fence) {
  std::vector<MissionItem> out;
  for (const FencePolygon& p : fence.polygons) {
    const uint16_t cmd = p.inclusion ? to_wire(MavCmd::NavFencePolygonVertexInclusion) : to_wire(MavCmd::NavFencePolygonVertexExclusion);
    for (const LatLon& v : p.vertices) {
      MissionItem it = make_item(cmd, to_wire(MavFrame::Global), v.lat_deg, v.lon_deg, 0.0);
      it.param1 = static_cast<float>(p.vertices.size());  // vertex count of this polygon
      out.push_back(it);
    }
  }
  for (const FenceCircle& c : fence.circles) {
    const uint16_t cmd = c.inclusion ? to_wire(MavCmd::NavFenceCircleInclusion) : to_wire(MavCmd::NavFenceCircleExclusion);
    MissionItem it = make_item(cmd, to_wire(MavFrame::Global), c.center.lat_deg, c.center.lon_deg, 0.0);
    it.param1 = static_cast<float>(c.radius_m);
    out.push_back(it);
  }
  renumber(out, to_wire(MavMissionType::Fence));
  return out;
}

std::vector<MissionItem> rally_items(const std::vector<RallyPoint>& points) {
  std::vector<MissionItem> out;
  for (const RallyPoint& r : points)
    out.push_back(make_item(to_wire(MavCmd::NavRallyPoint), to_wire(MavFrame::GlobalRelativeAlt), r.lat_deg, r.lon_deg, r.alt_m));
  renumber(out, to_wire(MavMissionType::Rally));
  return out;
}

std::string command_name(uint16_t command) {
  switch (static_cast<MavCmd>(command)) {
    case MavCmd::NavWaypoint: return "NAV_WAYPOINT";
    case MavCmd::NavLoiterUnlim: return "NAV_LOITER_UNLIM";
    case MavCmd::NavLoiterTurns: return "NAV_LOITER_TURNS";
    case MavCmd::NavLoiterTime: return "NAV_LOITER_TIME";
    case MavCmd::NavReturnToLaunch: return "NAV_RETURN_TO_LAUNCH";
    case MavCmd::NavLand: return "NAV_LAND";
    case MavCmd::NavTakeoff: return "NAV_TAKEOFF";
    case MavCmd::NavLoiterToAlt: return "NAV_LOITER_TO_ALT";
    case MavCmd::NavSplineWaypoint: return "NAV_SPLINE_WAYPOINT";
    case MavCmd::NavGuidedEnable: return "NAV_GUIDED_ENABLE";
    case MavCmd::NavDelay: return "NAV_DELAY";
    case MavCmd::ConditionDelay: return "CONDITION_DELAY";
    case MavCmd::ConditionDistance: return "CONDITION_DISTANCE";
    case MavCmd::ConditionYaw: return "CONDITION_YAW";
    case MavCmd::DoJump: return "DO_JUMP";
    case MavCmd::DoChangeSpeed: return "DO_CHANGE_SPEED";
    case MavCmd::DoSetHome: return "DO_SET_HOME";
    case MavCmd::DoSetServo: return "DO_SET_SERVO";
    case MavCmd::DoLandStart: return "DO_LAND_START";
    case MavCmd::DoSetRoiLocation: return "DO_SET_ROI_LOCATION";
    case MavCmd::DoSetRoiNone: return "DO_SET_ROI_NONE";
    case MavCmd::DoSetRoi: return "DO_SET_ROI";
    case MavCmd::DoMountControl: return "DO_MOUNT_CONTROL";
    case MavCmd::DoSetCamTriggDist: return "DO_SET_CAM_TRIGG_DIST";
    case MavCmd::NavFencePolygonVertexInclusion: return "NAV_FENCE_POLYGON_VERTEX_INCLUSION";
    case MavCmd::NavFencePolygonVertexExclusion: return "NAV_FENCE_POLYGON_VERTEX_EXCLUSION";
    case MavCmd::NavFenceCircleInclusion: return "NAV_FENCE_CIRCLE_INCLUSION";
    case MavCmd::NavFenceCircleExclusion: return "NAV_FENCE_CIRCLE_EXCLUSION";
    case MavCmd::NavRallyPoint: return "NAV_RALLY_POINT";
    default: return "MAV_CMD " + std::to_string(command);
  }
}

}  // namespace skyweave::mission
