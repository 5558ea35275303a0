#include "skyweave/mission/mission_plan.hpp"

#include <cctype>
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

// MAVLink's own spelling, derived from the one list of commands (mavlink/enums.hpp): NavTakeoff -> NAV_TAKEOFF.
std::string command_name(uint16_t command) {
  const std::string_view camel = mavlink::to_string(static_cast<MavCmd>(command));
  if (camel == "unknown") return "MAV_CMD " + std::to_string(command);
  std::string name;
  for (const char c : camel) {
    if (std::isupper(static_cast<unsigned char>(c)) && !name.empty()) name.push_back('_');
    name.push_back(static_cast<char>(std::toupper(static_cast<unsigned char>(c))));
  }
  return name;
}

}  // namespace skyweave::mission
