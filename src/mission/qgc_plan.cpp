// QGroundControl .plan (JSON) reader and writer. Format: QGC docs/en/qgc-dev-guide/file_formats/plan.md; the
// DO_JUMP doJumpId -> seq mapping follows QGC's MissionController::_loadJsonMissionFileV2.
#include <cmath>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "json_lines.hpp"
#include "number_text.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/mission/mission_files.hpp"

namespace skyweave::mission {
namespace {

using mavlink::to_wire;
using mavlink::MavCmd;

using nlohmann::json;

constexpr int kPlanFileVersion = 1;
constexpr int kMissionObjectVersion = 2;
constexpr int kGeoFenceVersion = 2;
constexpr int kRallyVersion = 2;

/// "/mission/items/3/params" -> "mission.items[3].params"
std::string pretty_pointer(const std::string& pointer) {
  std::string out;
  size_t i = 1;
  while (i <= pointer.size() && !pointer.empty()) {
    size_t j = pointer.find('/', i);
    if (j == std::string::npos) j = pointer.size();
    const std::string seg = pointer.substr(i, j - i);
    const bool index = !seg.empty() && seg.find_first_not_of("0123456789") == std::string::npos;
    if (index) out += "[" + seg + "]";
    else out += (out.empty() ? "" : ".") + seg;
    i = j + 1;
  }
  return out;
}

std::string type_name(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}

class PlanReader {
 public:
  PlanReader(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  MissionPlan read() {
    json root;
    try {
      root = json::parse(text_.begin(), text_.end());
    } catch (const json::parse_error& e) {
      std::string what = e.what();
      if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
      throw ConfigError(source_ + ":" + std::to_string(detail::line_at_offset(text_, e.byte == 0 ? 0 : e.byte - 1)) +
                        ": invalid JSON: " + what);
    } catch (const json::exception& e) {
      // out_of_range 406: a number too large for a double ("number overflow parsing '1e999'"); no offset given,
      // so find the quoted token in the text (found by fuzzing: it escaped as a non-ConfigError before)
      std::string what = e.what();
      if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
      size_t offset = 0;
      const auto q1 = what.find('\''), q2 = what.rfind('\'');
      if (q1 != std::string::npos && q2 > q1)
        if (const auto at = text_.find(what.substr(q1 + 1, q2 - q1 - 1)); at != std::string_view::npos) offset = at;
      throw ConfigError(source_ + ":" + std::to_string(detail::line_at_offset(text_, offset)) + ": invalid JSON: " + what);
    }
    lines_.emplace(text_);
    if (!root.is_object()) fail("", "a .plan file must be a JSON object");
    const json& file_type = require(root, "", "fileType");
    if (!file_type.is_string() || file_type.get<std::string>() != "Plan")
      fail("/fileType", "expected \"Plan\" (a QGroundControl plan file), got " + file_type.dump());
    const int version = integer(require(root, "", "version"), "/version", 0, 1000);
    if (version != kPlanFileVersion)
      fail("/version", "plan file version " + std::to_string(version) + " not supported (only 1)");

    MissionPlan plan;
    read_mission(require(root, "", "mission"), plan);
    if (root.contains("geoFence")) read_fence(root["geoFence"], plan.fence);
    if (root.contains("rallyPoints")) read_rally(root["rallyPoints"], plan.rally_points);
    return plan;
  }

 private:
  [[noreturn]] void fail(const std::string& pointer, const std::string& problem) const {
    std::string msg = source_ + ":" + std::to_string(lines_ ? lines_->line_of(pointer) : 1) + ": ";
    if (!pointer.empty()) msg += "field '" + pretty_pointer(pointer) + "': ";
    throw ConfigError(msg + problem);
  }

  [[noreturn]] void fail_item(size_t index, const std::string& field, const std::string& problem) const {
    const std::string ptr = "/mission/items/" + std::to_string(index);
    std::string msg = source_ + ":" + std::to_string(lines_->line_of(field.empty() ? ptr : ptr + "/" + field)) +
                      ": mission item " + std::to_string(index + 1) + " (mission.items[" + std::to_string(index) + "])";
    if (!field.empty()) msg += ", field '" + field + "'";
    throw ConfigError(msg + ": " + problem);
  }

  const json& require(const json& obj, const std::string& pointer, const char* key) const {
    if (!obj.contains(key)) {
      fail(pointer, std::string("missing required key '") + key + "'");
    }
    return obj[key];
  }

  double number(const json& v, const std::string& pointer) const {
    if (!v.is_number()) fail(pointer, "expected a number, got " + type_name(v));
    return v.get<double>();
  }

  // MISSION_ITEM_INT carries param1..4 and z as 32-bit floats: a larger value would become infinity, silently.
  double single(const json& v, const std::string& pointer) const {
    const double d = number(v, pointer);
    if (!detail::fits_float(d)) fail(pointer, v.dump() + " does not fit a 32-bit float (|x| <= 3.4e38)");
    return d;
  }

  int integer(const json& v, const std::string& pointer, long long lo, long long hi) const {
    if (!v.is_number()) fail(pointer, "expected an integer, got " + type_name(v));
    const double d = v.get<double>();
    if (d != std::floor(d)) fail(pointer, "expected an integer, got " + v.dump());
    if (d < static_cast<double>(lo) || d > static_cast<double>(hi))
      fail(pointer, v.dump() + " out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<int>(d);
  }

  LatLon lat_lon(const json& v, const std::string& pointer, size_t min_size, size_t max_size) const {
    if (!v.is_array() || v.size() < min_size || v.size() > max_size)
      fail(pointer, "expected [latitude, longitude" + std::string(max_size > 2 ? ", altitude]" : "]"));
    LatLon p{number(v[0], pointer + "/0"), number(v[1], pointer + "/1")};
    if (std::abs(p.lat_deg) > 90.0) fail(pointer + "/0", "latitude " + v[0].dump() + " out of range [-90, 90]");
    if (std::abs(p.lon_deg) > 180.0) fail(pointer + "/1", "longitude " + v[1].dump() + " out of range [-180, 180]");
    return p;
  }

  void read_mission(const json& m, MissionPlan& plan) {
    if (!m.is_object()) fail("/mission", "expected an object, got " + type_name(m));
    const int version = integer(require(m, "/mission", "version"), "/mission/version", 0, 1000);
    if (version != kMissionObjectVersion)
      fail("/mission/version", "mission object version " + std::to_string(version) + " not supported (only 2)");
    if (m.contains("cruiseSpeed")) plan.qgc.cruise_speed_m_s = number(m["cruiseSpeed"], "/mission/cruiseSpeed");
    if (m.contains("hoverSpeed")) plan.qgc.hover_speed_m_s = number(m["hoverSpeed"], "/mission/hoverSpeed");
    if (m.contains("firmwareType")) plan.qgc.firmware_type = integer(m["firmwareType"], "/mission/firmwareType", 0, 255);
    if (m.contains("vehicleType")) plan.qgc.vehicle_type = integer(m["vehicleType"], "/mission/vehicleType", 0, 255);
    if (m.contains("globalPlanAltitudeMode"))
      plan.qgc.global_plan_altitude_mode =
          integer(m["globalPlanAltitudeMode"], "/mission/globalPlanAltitudeMode", 0, 5);

    const json& home = require(m, "/mission", "plannedHomePosition");
    const LatLon h = lat_lon(home, "/mission/plannedHomePosition", 3, 3);
    plan.items.push_back(make_home_item(h.lat_deg, h.lon_deg, single(home[2], "/mission/plannedHomePosition/2")));

    const json& items = require(m, "/mission", "items");
    if (!items.is_array()) fail("/mission/items", "expected an array, got " + type_name(items));
    std::vector<int> jump_ids{0};  // per seq; home is 0
    for (size_t i = 0; i < items.size(); ++i) {
      int jump_id = static_cast<int>(i + 1);
      plan.items.push_back(read_item(items[i], i, jump_id));
      plan.items.back().seq = static_cast<uint16_t>(i + 1);
      jump_ids.push_back(jump_id);
    }
    // DO_JUMP param1 names the target's doJumpId in a .plan; the protocol wants its seq
    for (size_t s = 1; s < plan.items.size(); ++s) {
      MissionItem& it = plan.items[s];
      if (it.command != to_wire(MavCmd::DoJump)) continue;
      const float id = it.param1;
      size_t target = 0;
      for (size_t t = 1; t < jump_ids.size() && target == 0; ++t)
        if (static_cast<float>(jump_ids[t]) == id) target = t;
      if (target == 0)
        fail_item(s - 1, "params", "DO_JUMP target doJumpId " + detail::format_float(id) + " matches no item");
      it.param1 = static_cast<float>(target);
    }
  }

  MissionItem read_item(const json& v, size_t index, int& jump_id) const {
    const std::string ptr = "/mission/items/" + std::to_string(index);
    if (!v.is_object()) fail_item(index, "", "expected an object, got " + type_name(v));
    if (!v.contains("type") || !v["type"].is_string()) fail_item(index, "type", "missing or not a string");
    const std::string type = v["type"].get<std::string>();
    if (type == "ComplexItem") {
      const std::string kind =
          v.contains("complexItemType") && v["complexItemType"].is_string() ? v["complexItemType"].get<std::string>() : "?";
      fail_item(index, "", "ComplexItem '" + kind +
                               "' is not supported (only SimpleItem items can be flown; replace it with waypoints)");
    }
    if (type != "SimpleItem") fail_item(index, "type", "unknown item type '" + type + "' (expected SimpleItem)");

    auto field = [&](const char* key) -> const json& {
      if (!v.contains(key)) fail_item(index, "", std::string("missing required key '") + key + "'");
      return v[key];
    };
    MissionItem it;
    it.command = static_cast<uint16_t>(integer(field("command"), ptr + "/command", 0, 65535));
    it.frame = static_cast<uint8_t>(integer(field("frame"), ptr + "/frame", 0, 255));
    const json& ac = field("autoContinue");
    if (!ac.is_boolean()) fail_item(index, "autoContinue", "expected true or false, got " + type_name(ac));
    it.autocontinue = ac.get<bool>() ? 1 : 0;
    if (v.contains("doJumpId")) jump_id = integer(v["doJumpId"], ptr + "/doJumpId", -1, 65535);
    // QGC's per-item altitude presentation: checked here, regenerated on write
    if (v.contains("Altitude") && !v["Altitude"].is_null()) number(v["Altitude"], ptr + "/Altitude");
    if (v.contains("AltitudeMode")) integer(v["AltitudeMode"], ptr + "/AltitudeMode", 0, 5);
    if (v.contains("AMSLAltAboveTerrain") && !v["AMSLAltAboveTerrain"].is_null())
      number(v["AMSLAltAboveTerrain"], ptr + "/AMSLAltAboveTerrain");

    const json& params = field("params");
    if (!params.is_array() || params.size() != 7)
      fail_item(index, "params", "expected an array of 7 values (numbers, or null for NaN)");
    double p[7];
    for (size_t k = 0; k < 7; ++k) {
      const json& pk = params[k];
      if (pk.is_null()) p[k] = std::nan("");
      else if (pk.is_number()) p[k] = (k == 4 || k == 5) ? pk.get<double>() : single(pk, ptr + "/params/" + std::to_string(k));
      else fail(ptr + "/params/" + std::to_string(k), "expected a number or null, got " + type_name(pk));
    }
    it.param1 = static_cast<float>(p[0]);
    it.param2 = static_cast<float>(p[1]);
    it.param3 = static_cast<float>(p[2]);
    it.param4 = static_cast<float>(p[3]);
    it.z = static_cast<float>(p[6]);
    if (is_global_frame(it.frame) && xy_scale(it.frame, it.command) == 1e7) {
      if (std::abs(p[4]) > 90.0) fail(ptr + "/params/4", "latitude " + params[4].dump() + " out of range [-90, 90]");
      if (std::abs(p[5]) > 180.0)
        fail(ptr + "/params/5", "longitude " + params[5].dump() + " out of range [-180, 180]");
    }
    if (!it.set_param5(p[4])) fail(ptr + "/params/4", params[4].dump() + " does not fit MISSION_ITEM_INT.x");
    if (!it.set_param6(p[5])) fail(ptr + "/params/5", params[5].dump() + " does not fit MISSION_ITEM_INT.y");
    return it;
  }

  void read_fence(const json& f, GeoFence& fence) const {
    if (!f.is_object()) fail("/geoFence", "expected an object, got " + type_name(f));
    const int version = f.contains("version") ? integer(f["version"], "/geoFence/version", 0, 1000) : kGeoFenceVersion;
    if (version == 1) {
      // QGC's old layout: one inclusion polygon
      if (f.contains("polygon")) fence.polygons.push_back(polygon(f["polygon"], "/geoFence/polygon", true));
    } else if (version == kGeoFenceVersion) {
      if (f.contains("circles")) {
        const json& cs = f["circles"];
        if (!cs.is_array()) fail("/geoFence/circles", "expected an array");
        for (size_t i = 0; i < cs.size(); ++i) {
          const std::string ptr = "/geoFence/circles/" + std::to_string(i);
          const json& c = cs[i];
          if (!c.is_object() || !c.contains("circle") || !c["circle"].is_object())
            fail(ptr, "expected {\"circle\": {\"center\": [lat, lon], \"radius\": m}, \"inclusion\": bool}");
          FenceCircle fc;
          fc.center = lat_lon(require(c["circle"], ptr + "/circle", "center"), ptr + "/circle/center", 2, 2);
          fc.radius_m = number(require(c["circle"], ptr + "/circle", "radius"), ptr + "/circle/radius");
          if (!(fc.radius_m > 0.0)) fail(ptr + "/circle/radius", "radius must be positive");
          fc.inclusion = inclusion(c, ptr);
          fence.circles.push_back(fc);
        }
      }
      if (f.contains("polygons")) {
        const json& ps = f["polygons"];
        if (!ps.is_array()) fail("/geoFence/polygons", "expected an array");
        for (size_t i = 0; i < ps.size(); ++i) {
          const std::string ptr = "/geoFence/polygons/" + std::to_string(i);
          if (!ps[i].is_object()) fail(ptr, "expected {\"polygon\": [[lat, lon], ...], \"inclusion\": bool}");
          fence.polygons.push_back(polygon(require(ps[i], ptr, "polygon"), ptr + "/polygon", inclusion(ps[i], ptr)));
        }
      }
    } else {
      fail("/geoFence/version", "geofence version " + std::to_string(version) + " not supported (1 or 2)");
    }
    if (f.contains("breachReturn")) {
      const json& b = f["breachReturn"];
      const LatLon p = lat_lon(b, "/geoFence/breachReturn", 2, 3);
      fence.breach_return = std::array<double, 3>{p.lat_deg, p.lon_deg,
                                                  b.size() > 2 ? number(b[2], "/geoFence/breachReturn/2") : 0.0};
    }
  }

  bool inclusion(const json& obj, const std::string& ptr) const {
    if (!obj.contains("inclusion")) return true;
    if (!obj["inclusion"].is_boolean()) fail(ptr + "/inclusion", "expected true or false");
    return obj["inclusion"].get<bool>();
  }

  FencePolygon polygon(const json& v, const std::string& ptr, bool incl) const {
    if (!v.is_array() || v.size() < 3) fail(ptr, "expected an array of at least 3 [lat, lon] vertices");
    FencePolygon p;
    p.inclusion = incl;
    for (size_t i = 0; i < v.size(); ++i) p.vertices.push_back(lat_lon(v[i], ptr + "/" + std::to_string(i), 2, 2));
    return p;
  }

  void read_rally(const json& r, std::vector<RallyPoint>& out) const {
    if (!r.is_object()) fail("/rallyPoints", "expected an object, got " + type_name(r));
    if (r.contains("version")) {
      const int version = integer(r["version"], "/rallyPoints/version", 0, 1000);
      if (version != kRallyVersion) fail("/rallyPoints/version", "rally version " + std::to_string(version) + " not supported (only 2)");
    }
    if (!r.contains("points")) return;
    const json& ps = r["points"];
    if (!ps.is_array()) fail("/rallyPoints/points", "expected an array");
    for (size_t i = 0; i < ps.size(); ++i) {
      const std::string ptr = "/rallyPoints/points/" + std::to_string(i);
      const LatLon p = lat_lon(ps[i], ptr, 3, 3);
      out.push_back(RallyPoint{p.lat_deg, p.lon_deg, number(ps[i][2], ptr + "/2")});
    }
  }

  std::string_view text_;
  const std::string& source_;
  std::optional<detail::JsonLines> lines_;
};

json number_or_null(double v) { return std::isnan(v) ? json(nullptr) : json(v); }
json float_or_null(float v) { return std::isnan(v) ? json(nullptr) : json(detail::float_as_double(v)); }

/// QGC AltitudeMode for a global frame: 1 relative, 2 absolute (AMSL), 4 terrain frame.
int altitude_mode(uint8_t frame) {
  switch (frame) {
    case 0: case 5: return 2;
    case 10: case 11: return 4;
    default: return 1;
  }
}

json write_item(const MissionItem& it, size_t index) {
  json j;
  j["type"] = "SimpleItem";
  j["command"] = it.command;
  j["frame"] = it.frame;
  j["autoContinue"] = it.autocontinue != 0;
  j["doJumpId"] = index;  // = seq, so DO_JUMP's param1 (a seq) names it
  j["params"] = json::array({float_or_null(it.param1), float_or_null(it.param2), float_or_null(it.param3),
                             float_or_null(it.param4), number_or_null(it.param5()), number_or_null(it.param6()),
                             float_or_null(it.z)});
  if (is_global_frame(it.frame)) {
    j["AMSLAltAboveTerrain"] = nullptr;
    j["Altitude"] = float_or_null(it.z);
    j["AltitudeMode"] = altitude_mode(it.frame);
  }
  return j;
}

json lat_lon_json(const LatLon& p) { return json::array({p.lat_deg, p.lon_deg}); }

}  // namespace

MissionPlan parse_qgc_plan(std::string_view text, const std::string& source) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  return PlanReader(text, source).read();
}

std::string format_qgc_plan(const MissionPlan& plan) {
  if (plan.items.empty()) throw ConfigError("cannot write a .plan without a home item (item 0)");
  const MissionItem& home = plan.items[0];
  json items = json::array();
  for (size_t i = 1; i < plan.items.size(); ++i) items.push_back(write_item(plan.items[i], i));

  json mission;
  mission["version"] = kMissionObjectVersion;
  mission["cruiseSpeed"] = plan.qgc.cruise_speed_m_s;
  mission["hoverSpeed"] = plan.qgc.hover_speed_m_s;
  mission["firmwareType"] = plan.qgc.firmware_type;
  mission["vehicleType"] = plan.qgc.vehicle_type;
  mission["globalPlanAltitudeMode"] = plan.qgc.global_plan_altitude_mode;
  mission["items"] = std::move(items);
  mission["plannedHomePosition"] =
      json::array({number_or_null(home.param5()), number_or_null(home.param6()), float_or_null(home.z)});

  json circles = json::array();
  for (const FenceCircle& c : plan.fence.circles)
    circles.push_back({{"circle", {{"center", lat_lon_json(c.center)}, {"radius", c.radius_m}}},
                       {"inclusion", c.inclusion},
                       {"version", 1}});
  json polygons = json::array();
  for (const FencePolygon& p : plan.fence.polygons) {
    json vs = json::array();
    for (const LatLon& v : p.vertices) vs.push_back(lat_lon_json(v));
    polygons.push_back({{"polygon", std::move(vs)}, {"inclusion", p.inclusion}, {"version", 1}});
  }
  json fence = {{"circles", std::move(circles)}, {"polygons", std::move(polygons)}, {"version", kGeoFenceVersion}};
  if (plan.fence.breach_return) {
    const auto& b = *plan.fence.breach_return;
    fence["breachReturn"] = json::array({b[0], b[1], b[2]});
  }
  json points = json::array();
  for (const RallyPoint& r : plan.rally_points) points.push_back(json::array({r.lat_deg, r.lon_deg, r.alt_m}));

  json root;
  root["fileType"] = "Plan";
  root["groundStation"] = "skyweave";
  root["version"] = kPlanFileVersion;
  root["mission"] = std::move(mission);
  root["geoFence"] = std::move(fence);
  root["rallyPoints"] = {{"points", std::move(points)}, {"version", kRallyVersion}};
  return root.dump(4) + "\n";
}

}  // namespace skyweave::mission
