#include "skyweave/mission/mission_plan.hpp"

#include <cmath>

namespace skyweave::mission {

bool is_global_frame(uint8_t frame) {
  switch (frame) {
    case 0:   // GLOBAL
    case 3:   // GLOBAL_RELATIVE_ALT
    case 5:   // GLOBAL_INT
    case 6:   // GLOBAL_RELATIVE_ALT_INT
    case 10:  // GLOBAL_TERRAIN_ALT
    case 11:  // GLOBAL_TERRAIN_ALT_INT
      return true;
    default:
      return false;
  }
}

bool is_local_frame(uint8_t frame) {
  switch (frame) {
    case 1: case 4: case 7: case 8: case 9: case 12: case 20: case 21:
      return true;
    default:
      return false;
  }
}

double xy_scale(uint8_t frame, uint16_t command) {
  switch (command) {
    case 202:    // DO_DIGICAM_CONFIGURE
    case 203:    // DO_DIGICAM_CONTROL
    case 1000:   // DO_GIMBAL_MANAGER_PITCHYAW
    case 42703:  // NAV_ATTITUDE_TIME
      return 1.0;
    default:
      return is_local_frame(frame) ? 1e4 : 1e7;
  }
}

namespace {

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
  MissionItem home = make_item(kCmdNavWaypoint, kFrameGlobal, lat_deg, lon_deg, alt_amsl_m);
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
    const uint16_t cmd = p.inclusion ? kCmdNavFencePolygonVertexInclusion : kCmdNavFencePolygonVertexExclusion;
    for (const LatLon& v : p.vertices) {
      MissionItem it = make_item(cmd, kFrameGlobal, v.lat_deg, v.lon_deg, 0.0);
      it.param1 = static_cast<float>(p.vertices.size());  // vertex count of this polygon
      out.push_back(it);
    }
  }
  for (const FenceCircle& c : fence.circles) {
    const uint16_t cmd = c.inclusion ? kCmdNavFenceCircleInclusion : kCmdNavFenceCircleExclusion;
    MissionItem it = make_item(cmd, kFrameGlobal, c.center.lat_deg, c.center.lon_deg, 0.0);
    it.param1 = static_cast<float>(c.radius_m);
    out.push_back(it);
  }
  renumber(out, kTypeFence);
  return out;
}

std::vector<MissionItem> rally_items(const std::vector<RallyPoint>& points) {
  std::vector<MissionItem> out;
  for (const RallyPoint& r : points)
    out.push_back(make_item(kCmdNavRallyPoint, kFrameGlobalRelativeAlt, r.lat_deg, r.lon_deg, r.alt_m));
  renumber(out, kTypeRally);
  return out;
}

std::string command_name(uint16_t command) {
  switch (command) {
    case 16: return "NAV_WAYPOINT";
    case 17: return "NAV_LOITER_UNLIM";
    case 18: return "NAV_LOITER_TURNS";
    case 19: return "NAV_LOITER_TIME";
    case 20: return "NAV_RETURN_TO_LAUNCH";
    case 21: return "NAV_LAND";
    case 22: return "NAV_TAKEOFF";
    case 31: return "NAV_LOITER_TO_ALT";
    case 82: return "NAV_SPLINE_WAYPOINT";
    case 92: return "NAV_GUIDED_ENABLE";
    case 93: return "NAV_DELAY";
    case 112: return "CONDITION_DELAY";
    case 114: return "CONDITION_DISTANCE";
    case 115: return "CONDITION_YAW";
    case 177: return "DO_JUMP";
    case 178: return "DO_CHANGE_SPEED";
    case 179: return "DO_SET_HOME";
    case 183: return "DO_SET_SERVO";
    case 189: return "DO_LAND_START";
    case 195: return "DO_SET_ROI_LOCATION";
    case 197: return "DO_SET_ROI_NONE";
    case 201: return "DO_SET_ROI";
    case 205: return "DO_MOUNT_CONTROL";
    case 206: return "DO_SET_CAM_TRIGG_DIST";
    case 5001: return "NAV_FENCE_POLYGON_VERTEX_INCLUSION";
    case 5002: return "NAV_FENCE_POLYGON_VERTEX_EXCLUSION";
    case 5003: return "NAV_FENCE_CIRCLE_INCLUSION";
    case 5004: return "NAV_FENCE_CIRCLE_EXCLUSION";
    case 5100: return "NAV_RALLY_POINT";
    default: return "MAV_CMD " + std::to_string(command);
  }
}

}  // namespace skyweave::mission
