// Scenario YAML -> ScenarioConfig. Every error names file, line and field; unknown keys are errors so
// typos never pass silently.
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include "skyweave/autopilot/param_check.hpp"
#include "skyweave/core/suggest.hpp"
#include "skyweave/core/text_file.hpp"
#include "skyweave/engine/scenario.hpp"
#include "skyweave/net/faults.hpp"

namespace skyweave::engine {
namespace {

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  std::string where(const YAML::Node& n) const {
    for (const auto& [node, text] : from_command_line_)
      if (node.is(n)) return text;
    const auto m = n.Mark();
    if (m.line < 0) return file_;
    return file_ + ":" + std::to_string(m.line + 1);
  }
  /// `n` came from the command line (`--set KEY=VALUE`): its marks count lines of VALUE, not of the file, so
  /// messages about it name the option instead.
  void note_from_command_line(const YAML::Node& n, const std::string& text) {
    from_command_line_.emplace_back(n, text);
    if (n.IsMap()) {
      for (const auto& kv : n) {
        note_from_command_line(kv.first, text);
        note_from_command_line(kv.second, text);
      }
    } else if (n.IsSequence()) {
      for (const auto& item : n) note_from_command_line(item, text);
    }
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& field, const std::string& problem) const {
    throw ConfigError(where(n) + ": field '" + field + "': " + problem);
  }
  void require_map(const YAML::Node& n, const std::string& field) const {
    if (!n.IsMap()) fail(n, field, "expected a mapping (key: value lines)");
  }
  void check_keys(const YAML::Node& map, const std::string& ctx, const std::set<std::string>& allowed) const {
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        const std::string hint = did_you_mean(key, std::vector<std::string_view>(allowed.begin(), allowed.end()));
        fail(kv.first, ctx.empty() ? key : ctx + "." + key, "unknown field" + hint + "; expected one of: " + list);
      }
    }
  }
  std::string scalar(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(n, field, "expected a single value");
    return n.Scalar();
  }
  double number(const YAML::Node& n, const std::string& field) const {
    const std::string s = scalar(n, field);
    char* end = nullptr;
    const double d = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(d)) fail(n, field, "expected a number, got '" + s + "'");
    return d;
  }
  double number_in(const YAML::Node& n, const std::string& field, double lo, double hi) const {
    const double d = number(n, field);
    if (d < lo || d > hi) {
      std::ostringstream os;
      os << "value " << d << " is outside [" << lo << ", " << hi << "]";
      fail(n, field, os.str());
    }
    return d;
  }
  long long integer(const YAML::Node& n, const std::string& field, long long lo, long long hi) const {
    const std::string s = scalar(n, field);
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0') fail(n, field, "expected an integer, got '" + s + "'");
    if (errno == ERANGE || v < lo || v > hi) fail(n, field, "value " + s + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  bool boolean(const YAML::Node& n, const std::string& field) const {
    const std::string s = scalar(n, field);
    if (s == "true" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "no" || s == "off") return false;
    fail(n, field, "expected true or false, got '" + s + "'");
  }
  // nested mapping -> flat dotted Settings keys, remembering each value's line
  void flatten(const YAML::Node& n, const std::string& prefix, Settings& out) const {
    if (n.IsMap()) {
      for (const auto& kv : n) {
        const std::string key = kv.first.as<std::string>();
        flatten(kv.second, prefix.empty() ? key : prefix + "." + key, out);
      }
    } else if (n.IsSequence()) {
      size_t i = 0;
      for (const auto& item : n) flatten(item, prefix + "." + std::to_string(i++), out);
    } else if (n.IsScalar()) {
      out.set(prefix, n.Scalar(), where(n));
    } else if (n.IsNull()) {
      out.set(prefix, "", where(n));
    }
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::pair<YAML::Node, std::string>> from_command_line_;
};

// Vehicles sit within this of home (north/east offsets and grid spacings): the local tangent plane skyweave flies
// on is meant for a field, not a continent, and 1e300 m would silently become another latitude.
constexpr double kMaxOffsetM = 100'000.0;

void apply_override(YAML::Node root, const Override& o, const std::string& file, Reader& r) {
  std::vector<std::string> parts;
  size_t from = 0;
  for (;;) {  // "a..b", ".a" and "a." name no field: refused rather than read as "a.b" / "a"
    const size_t dot = o.key.find('.', from);
    parts.push_back(o.key.substr(from, dot == std::string::npos ? std::string::npos : dot - from));
    if (parts.back().empty()) throw ConfigError("--set " + o.key + "=" + o.value + ": empty field name in the key");
    if (dot == std::string::npos) break;
    from = dot + 1;
  }
  YAML::Node node = root;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    const std::string& p = parts[i];
    if (node.IsSequence()) {
      char* end = nullptr;
      const long idx = std::strtol(p.c_str(), &end, 10);
      if (*end != '\0' || idx < 0 || static_cast<size_t>(idx) >= node.size())
        throw ConfigError("--set " + o.key + ": '" + p + "' is not an index of the list in " + file);
      node.reset(node[static_cast<size_t>(idx)]);
    } else {
      if (node[p].IsDefined() && !node[p].IsMap() && !node[p].IsSequence())
        throw ConfigError("--set " + o.key + ": '" + p + "' is a single value in " + file + ", it has no fields");
      if (!node[p].IsDefined()) node[p] = YAML::Node(YAML::NodeType::Map);
      node.reset(node[p]);
    }
  }
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set " + o.key + "=" + o.value + ": not a YAML value: " + e.msg);
  }
  if (node.IsSequence()) {
    char* end = nullptr;
    const long idx = std::strtol(parts.back().c_str(), &end, 10);
    if (*end != '\0' || idx < 0 || static_cast<size_t>(idx) >= node.size())
      throw ConfigError("--set " + o.key + ": bad list index '" + parts.back() + "'");
    node[static_cast<size_t>(idx)] = value;
  } else {
    node[parts.back()] = value;
    for (const auto& kv : node)
      if (kv.first.Scalar() == parts.back()) r.note_from_command_line(kv.first, "--set " + o.key + "=" + o.value);
  }
  r.note_from_command_line(value, "--set " + o.key + "=" + o.value);
}

std::vector<std::pair<std::string, double>> parse_autopilot_map(const Reader& r, const YAML::Node& n, const std::string& field) {
  r.require_map(n, field);
  std::vector<std::pair<std::string, double>> out;
  for (const auto& kv : n) {
    const std::string name = kv.first.as<std::string>();
    const double value = r.number(kv.second, field + "." + name);
    if (const auto problem = autopilot::param_override_problem(name, value)) r.fail(kv.first, field + "." + name, *problem);
    out.emplace_back(name, value);
  }
  return out;
}

/// An ArduPilot .parm file named by a `defaults:` field, relative to the scenario's folder.
std::vector<std::pair<std::string, double>> load_defaults(const Reader& r, const YAML::Node& n, const std::string& field,
                                                          const std::string& base_dir) {
  std::string path = r.scalar(n, field);
  if (!path.empty() && path[0] != '/') path = base_dir + path;
  try {
    return load_parm_file(path);
  } catch (const ConfigError& e) {
    r.fail(n, field, e.what());
  }
}

/// "HOST:PORT" (the last ':' splits, so the host may be a bare IPv6 address in brackets); `field` names it.
std::pair<std::string, uint16_t> host_port(const Reader& r, const YAML::Node& n, const std::string& field,
                                           const std::string& text, const std::string& example,
                                           const std::string& as_written) {
  const size_t colon = text.rfind(':');
  std::string host = colon == std::string::npos ? "" : text.substr(0, colon);
  const std::string port = colon == std::string::npos ? "" : text.substr(colon + 1);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  char* end = nullptr;
  const long p = port.empty() ? -1 : std::strtol(port.c_str(), &end, 10);
  if (host.empty() || p < 1 || p > 65535 || *end != '\0')
    r.fail(n, field, "'" + as_written + "' is not " + example);
  return {host, static_cast<uint16_t>(p)};
}

/// `net: simulated` (the default) or `net: {bridge: udp:BIND_ADDR:PORT, peer: ADDR:PORT}`.
std::optional<NetBridgeConfig> parse_vehicle_net(const Reader& r, const YAML::Node& n, const std::string& field) {
  if (n.IsScalar()) {
    if (n.Scalar() == "simulated") return std::nullopt;
    r.fail(n, field, "expected 'simulated' or {bridge: udp:BIND_ADDR:PORT, peer: ADDR:PORT}");
  }
  r.require_map(n, field);
  r.check_keys(n, field, {"bridge", "peer"});
  if (!n["bridge"] || !n["peer"]) r.fail(n, field, "a bridge needs both 'bridge: udp:BIND_ADDR:PORT' and 'peer: ADDR:PORT'");
  NetBridgeConfig b;
  b.where = r.where(n) + ": field '" + field + "'";
  const std::string bind = r.scalar(n["bridge"], field + ".bridge");
  if (bind.rfind("udp:", 0) != 0) r.fail(n["bridge"], field + ".bridge", "'" + bind + "' is not udp:BIND_ADDR:PORT");
  std::tie(b.bind_host, b.bind_port) =
      host_port(r, n["bridge"], field + ".bridge", bind.substr(4), "udp:BIND_ADDR:PORT (e.g. udp:0.0.0.0:14601)", bind);
  const std::string peer = r.scalar(n["peer"], field + ".peer");
  std::tie(b.peer_host, b.peer_port) = host_port(r, n["peer"], field + ".peer", peer.rfind("udp:", 0) == 0 ? peer.substr(4) : peer,
                                                 "ADDR:PORT (e.g. 192.168.1.12:14601)", peer);
  return b;
}

/// `fc: builtin` or `fc: {connect: ENDPOINT}`. The endpoint's syntax is io::parse_endpoint's to judge (the io
/// layer, which the engine does not depend on): the apps check it with `where` before anything runs.
FcConfig parse_fc(const Reader& r, const YAML::Node& n, const std::string& ctx) {
  const std::string field = ctx + ".fc";
  const char* expected = "expected builtin or {connect: ENDPOINT}, e.g. {connect: tcp:127.0.0.1:5760}";
  if (n.IsScalar()) {
    if (n.Scalar() != "builtin") r.fail(n, field, "'" + n.Scalar() + "': " + expected);
    return {};
  }
  if (!n.IsMap()) r.fail(n, field, expected);
  r.check_keys(n, field, {"connect"});
  if (!n["connect"]) r.fail(n, field, std::string("missing 'connect'; ") + expected);
  FcConfig fc;
  fc.connect = r.scalar(n["connect"], field + ".connect");
  if (fc.connect.empty()) r.fail(n["connect"], field + ".connect", expected);
  fc.where = r.where(n["connect"]) + ": field '" + field + ".connect'";
  return fc;
}

/// `companion_failsafe: {action: land|rtl|off, timeout_s: 2..120}` over `base` (skyweave's own setting: a silent
/// companion triggers the built-in flight controller's failsafe; autopilot/companion_failsafe.hpp).
autopilot::CompanionFailsafe parse_companion_failsafe(const Reader& r, const YAML::Node& n, const std::string& field,
                                                      autopilot::CompanionFailsafe base) {
  using Action = autopilot::CompanionFailsafe::Action;
  r.require_map(n, field);
  r.check_keys(n, field, {"action", "timeout_s"});
  if (n["action"]) {
    const std::string a = r.scalar(n["action"], field + ".action");
    if (a == "land") {
      base.action = Action::Land;
    } else if (a == "rtl") {
      base.action = Action::Rtl;
    } else if (a == "off") {
      base.action = Action::Off;
    } else {
      r.fail(n["action"], field + ".action", "expected land, rtl or off, got '" + a + "'");
    }
  }
  // FS_GCS_TIMEOUT's range; the agent sends HEARTBEAT at 1 Hz, so less than 2 s would trip on one late beat
  if (n["timeout_s"]) base.timeout = Duration::from_seconds(r.number_in(n["timeout_s"], field + ".timeout_s", 2, 120));
  return base;
}

/// `battery: {capacity_mah, cells, internal_resistance_ohm, initial_charge_pct, unlimited}` over `base` (the simulated
/// pack, autopilot/battery_config.hpp; the flight controller's BATT_* monitor is configured from it).
autopilot::BatteryConfig parse_battery(const Reader& r, const YAML::Node& n, const std::string& field,
                                       autopilot::BatteryConfig base) {
  r.require_map(n, field);
  r.check_keys(n, field, {"capacity_mah", "cells", "internal_resistance_ohm", "initial_charge_pct", "unlimited"});
  if (n["capacity_mah"]) base.capacity_mah = r.number_in(n["capacity_mah"], field + ".capacity_mah", 1, 1e6);
  if (n["cells"]) base.cells = static_cast<int>(r.integer(n["cells"], field + ".cells", 1, 14));  // BATT_LOW_VOLT up to 49 V
  if (n["internal_resistance_ohm"])
    base.internal_resistance_ohm = r.number_in(n["internal_resistance_ohm"], field + ".internal_resistance_ohm", 0, 10);
  if (n["initial_charge_pct"])
    base.initial_charge_pct = r.number_in(n["initial_charge_pct"], field + ".initial_charge_pct", 0, 100);
  if (n["unlimited"]) base.unlimited = r.boolean(n["unlimited"], field + ".unlimited");
  return base;
}

std::vector<VehicleConfig> parse_vehicle(const Reader& r, const YAML::Node& v, size_t index, MavId next_id,
                                         const std::string& base_dir, const autopilot::CompanionFailsafe& common_fs,
                                         double common_warmup_s, const autopilot::BatteryConfig& common_battery) {
  const std::string ctx = "vehicles." + std::to_string(index);
  r.require_map(v, ctx);
  r.check_keys(v, ctx, {"id", "count", "north_m", "east_m", "yaw_deg", "spacing_north_m", "spacing_east_m", "columns",
                        "mission", "params", "start_s", "autopilot", "defaults", "fc", "net", "ncu_port",
                        "companion_failsafe", "ekf_warmup_s", "battery"});
  const long long count = v["count"] ? r.integer(v["count"], ctx + ".count", 1, 65000) : 1;
  const long long first_id = v["id"] ? r.integer(v["id"], ctx + ".id", 1, 65534) : next_id;
  VehicleConfig base;
  base.where = r.where(v);
  base.north_m = v["north_m"] ? r.number_in(v["north_m"], ctx + ".north_m", -kMaxOffsetM, kMaxOffsetM) : 0.0;
  base.east_m = v["east_m"] ? r.number_in(v["east_m"], ctx + ".east_m", -kMaxOffsetM, kMaxOffsetM) : 0.0;
  base.yaw_deg = v["yaw_deg"] ? r.number_in(v["yaw_deg"], ctx + ".yaw_deg", -360, 360) : 0.0;
  base.mission = v["mission"] ? r.scalar(v["mission"], ctx + ".mission") : "";
  if (v["mission"]) base.mission_where = r.where(v["mission"]) + ": field '" + ctx + ".mission'";
  if (v["start_s"]) base.start_delay = Duration::from_seconds(r.number_in(v["start_s"], ctx + ".start_s", 0, 1e9));
  if (v["defaults"]) base.autopilot_params = load_defaults(r, v["defaults"], ctx + ".defaults", base_dir);
  if (v["autopilot"]) {
    auto extra = parse_autopilot_map(r, v["autopilot"], ctx + ".autopilot");
    base.autopilot_params.insert(base.autopilot_params.end(), extra.begin(), extra.end());
  }
  if (v["fc"]) base.fc = parse_fc(r, v["fc"], ctx);
  base.companion_failsafe = v["companion_failsafe"]
                                ? parse_companion_failsafe(r, v["companion_failsafe"], ctx + ".companion_failsafe", common_fs)
                                : common_fs;
  base.ekf_warmup_s = v["ekf_warmup_s"] ? r.number_in(v["ekf_warmup_s"], ctx + ".ekf_warmup_s", 0, 3600) : common_warmup_s;
  base.battery = v["battery"] ? parse_battery(r, v["battery"], ctx + ".battery", common_battery) : common_battery;
  if (base.fc.external()) {
    // one endpoint is one flight controller; and parameters are the external FC's own business
    if (count > 1) r.fail(v["count"], ctx + ".count", "an external flight controller (fc: {connect: ...}) is one vehicle; give each its own entry");
    for (const char* key : {"autopilot", "defaults"})
      if (v[key]) r.fail(v[key], ctx + "." + key, "not applied to an external flight controller; set its parameters on it");
    if (v["companion_failsafe"])
      r.fail(v["companion_failsafe"], ctx + ".companion_failsafe", "the built-in flight controller's; an external one applies its own failsafes");
    if (v["ekf_warmup_s"])
      r.fail(v["ekf_warmup_s"], ctx + ".ekf_warmup_s", "the built-in flight controller's; an external one has its own start-up");
    if (v["battery"]) r.fail(v["battery"], ctx + ".battery", "the built-in flight controller's simulated pack; an external one has its own");
  }
  const double sn = v["spacing_north_m"] ? r.number_in(v["spacing_north_m"], ctx + ".spacing_north_m", -kMaxOffsetM, kMaxOffsetM)
                                          : (count > 1 ? 9.0 : 0.0);
  const double se = v["spacing_east_m"] ? r.number_in(v["spacing_east_m"], ctx + ".spacing_east_m", -kMaxOffsetM, kMaxOffsetM) : 0.0;
  const long long columns = v["columns"] ? r.integer(v["columns"], ctx + ".columns", 1, 65000) : count;
  if (v["net"]) base.bridge = parse_vehicle_net(r, v["net"], ctx + ".net");
  if (base.bridge && count > 1) r.fail(v["net"], ctx + ".net", "a bridge belongs to one vehicle; give it its own entry (no count:)");
  if (v["ncu_port"]) {
    base.ncu_port = static_cast<uint16_t>(r.integer(v["ncu_port"], ctx + ".ncu_port", 1, 65535));
    base.ncu_port_where = r.where(v["ncu_port"]) + ": field '" + ctx + ".ncu_port'";
    if (count > 1) r.fail(v["ncu_port"], ctx + ".ncu_port", "a port belongs to one vehicle; give it its own entry (no count:)");
  }
  if (first_id + count - 1 > 65534) r.fail(v, ctx + ".count", "ids would exceed 65534");

  std::vector<VehicleConfig> out;
  for (long long k = 0; k < count; ++k) {
    VehicleConfig c = base;
    c.id = static_cast<MavId>(first_id + k);
    c.north_m = base.north_m + sn * static_cast<double>(k / columns);
    c.east_m = base.east_m + se * static_cast<double>(k % columns);
    if (columns == count) {  // a line: spacing applies along both axes
      c.north_m = base.north_m + sn * static_cast<double>(k);
      c.east_m = base.east_m + se * static_cast<double>(k);
    }
    c.mission_params = Settings("vehicle " + std::to_string(c.id) + " mission '" + c.mission + "' params");
    if (v["params"]) {
      r.require_map(v["params"], ctx + ".params");
      r.flatten(v["params"], "", c.mission_params);
    }
    out.push_back(std::move(c));
  }
  return out;
}

void parse_identity(const YAML::Node& root, const Reader& r, ScenarioConfig& sc) {
  if (!root["name"]) throw ConfigError(r.file() + ": missing required field 'name'");
  sc.name = r.scalar(root["name"], "name");
  if (sc.name.empty() || sc.name.find('/') != std::string::npos) r.fail(root["name"], "name", "must be non-empty and contain no '/'");
  if (root["description"]) sc.description = r.scalar(root["description"], "description");
  if (root["seed"]) {
    try {
      sc.seed = parse_seed(r.scalar(root["seed"], "seed"));
    } catch (const ConfigError& e) {
      r.fail(root["seed"], "seed", e.what());
    }
  }
}

void parse_run_length(const YAML::Node& root, const Reader& r, ScenarioConfig& sc) {
  if (root["duration_s"]) {
    const auto& d = root["duration_s"];
    if (d.IsScalar() && (d.Scalar() == "none" || d.Scalar() == "unlimited")) {
      sc.duration.reset();
    } else {
      sc.duration = Duration::from_seconds(r.number_in(d, "duration_s", 0.001, 1e7));
    }
  } else {
    sc.duration = Duration::s(600);
  }
  if (root["stop_when_done"]) sc.stop_when_done = r.boolean(root["stop_when_done"], "stop_when_done");
}

void parse_home(const YAML::Node& root, const Reader& r, ScenarioConfig& sc) {
  if (!root["home"]) return;
  const auto& h = root["home"];
  r.require_map(h, "home");
  r.check_keys(h, "home", {"lat_deg", "lon_deg", "alt_m"});
  if (h["lat_deg"]) sc.home.lat_deg = r.number_in(h["lat_deg"], "home.lat_deg", -89.9, 89.9);
  if (h["lon_deg"]) sc.home.lon_deg = r.number_in(h["lon_deg"], "home.lon_deg", -180, 180);
  if (h["alt_m"]) sc.home.alt_m = r.number_in(h["alt_m"], "home.alt_m", -500, 9000);
}

void parse_rates_and_signing(const YAML::Node& root, const Reader& r, ScenarioConfig& sc) {
  if (root["loop_rate_hz"]) sc.loop_rate_hz = r.number_in(root["loop_rate_hz"], "loop_rate_hz", 50, 2000);
  if (root["telemetry_rate_hz"]) sc.telemetry_rate_hz = r.number_in(root["telemetry_rate_hz"], "telemetry_rate_hz", 0.1, 400);
  if (root["signing_key"]) {
    sc.signing_key = parse_signing_key_hex(r.scalar(root["signing_key"], "signing_key"));
    if (!sc.signing_key) r.fail(root["signing_key"], "signing_key", "expected 64 hex digits (a 32-byte MAVLink signing key)");
  }
}

void parse_network(const YAML::Node& root, const Reader& r, ScenarioConfig& sc) {
  if (!root["network"]) return;
  const auto& n = root["network"];
  r.require_map(n, "network");
  r.flatten(n, "", sc.network);
  sc.network_model = sc.network.get_string("model", "range");
}

/// `network: faults:` (net/faults.hpp), once the vehicles are known: a partition may name only the scenario's MAVs.
void check_network_faults(const ScenarioConfig& sc) {
  std::set<MavId> ids;
  for (const auto& v : sc.vehicles) ids.insert(v.id);
  (void)net::fault_schedule_from_settings(sc.network, &ids);
}

/// `defaults:` and `autopilot:` at the top level: parameters every vehicle starts from.
std::vector<std::pair<std::string, double>> parse_common_autopilot(const YAML::Node& root, const Reader& r,
                                                                   const std::string& base_dir) {
  std::vector<std::pair<std::string, double>> common;
  if (root["defaults"]) common = load_defaults(r, root["defaults"], "defaults", base_dir);
  if (root["autopilot"]) {
    auto extra = parse_autopilot_map(r, root["autopilot"], "autopilot");
    common.insert(common.end(), extra.begin(), extra.end());
  }
  return common;
}

void parse_vehicles(const YAML::Node& root, const Reader& r, const std::string& base_dir,
                    const std::vector<std::pair<std::string, double>>& common, ScenarioConfig& sc) {
  if (!root["vehicles"] || !root["vehicles"].IsSequence() || root["vehicles"].size() == 0)
    throw ConfigError(r.where(root["vehicles"] ? root["vehicles"] : root) + ": field 'vehicles': expected a non-empty list");
  MavId next_id = 1;
  std::set<MavId> seen;
  size_t index = 0;
  for (const auto& v : root["vehicles"]) {
    for (auto& c : parse_vehicle(r, v, index, next_id, base_dir, sc.companion_failsafe, sc.ekf_warmup_s, sc.battery)) {
      if (!seen.insert(c.id).second) r.fail(v, "vehicles." + std::to_string(index) + ".id", "duplicate vehicle id " + std::to_string(c.id));
      c.autopilot_params.insert(c.autopilot_params.begin(), common.begin(), common.end());
      next_id = static_cast<MavId>(c.id + 1);
      sc.vehicles.push_back(std::move(c));
    }
    ++index;
  }
  std::sort(sc.vehicles.begin(), sc.vehicles.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
}

/// `energy_model: {a_j_per_m, b_j_per_deg}`: the paper's linear model reported beside the simulated energy.
void parse_energy_model(const YAML::Node& root, const Reader& r, ScenarioConfig& sc) {
  if (!root["energy_model"]) return;
  const auto& n = root["energy_model"];
  r.require_map(n, "energy_model");
  r.check_keys(n, "energy_model", {"a_j_per_m", "b_j_per_deg"});
  if (n["a_j_per_m"]) sc.energy_model.a_j_per_m = r.number_in(n["a_j_per_m"], "energy_model.a_j_per_m", 0, 1e6);
  if (n["b_j_per_deg"]) sc.energy_model.b_j_per_deg = r.number_in(n["b_j_per_deg"], "energy_model.b_j_per_deg", 0, 1e6);
}

/// `follow: {pairs: [[FOLLOWER, LEADER], ...], steady: {mav, from_event, to_event, settle_s}, gap_m}`.
void parse_follow(const YAML::Node& root, const Reader& r, ScenarioConfig& sc) {
  if (!root["follow"]) return;
  const auto& f = root["follow"];
  r.require_map(f, "follow");
  r.check_keys(f, "follow", {"pairs", "steady", "gap_m"});
  std::set<MavId> ids;
  for (const auto& v : sc.vehicles) ids.insert(v.id);
  auto vehicle_id = [&](const YAML::Node& n, const std::string& field) {
    const auto id = static_cast<MavId>(r.integer(n, field, 1, 65534));
    if (!ids.count(id)) r.fail(n, field, "no vehicle has id " + std::to_string(id));
    return id;
  };
  FollowMetricsConfig c;
  const auto& pairs = f["pairs"];
  if (!pairs || !pairs.IsSequence() || pairs.size() == 0)
    r.fail(pairs ? pairs : f, "follow.pairs", "expected a list of [FOLLOWER, LEADER] vehicle ids, e.g. [[2, 1], [3, 2]]");
  size_t i = 0;
  for (const auto& p : pairs) {
    const std::string field = "follow.pairs." + std::to_string(i++);
    if (!p.IsSequence() || p.size() != 2) r.fail(p, field, "expected [FOLLOWER, LEADER]");
    c.pairs.push_back({vehicle_id(p[0], field + ".0"), vehicle_id(p[1], field + ".1")});
    if (c.pairs.back().follower == c.pairs.back().leader) r.fail(p, field, "a vehicle cannot follow itself");
  }
  const auto& st = f["steady"];
  if (!st) r.fail(f, "follow.steady", "missing: {mav: ID, from_event: route_start, to_event: route_end, settle_s: S}");
  r.require_map(st, "follow.steady");
  r.check_keys(st, "follow.steady", {"mav", "from_event", "to_event", "settle_s"});
  if (!st["mav"]) r.fail(st, "follow.steady.mav", "missing: the vehicle whose events bound steady flight");
  c.steady_mav = vehicle_id(st["mav"], "follow.steady.mav");
  if (st["from_event"]) c.from_event = r.scalar(st["from_event"], "follow.steady.from_event");
  if (st["to_event"]) c.to_event = r.scalar(st["to_event"], "follow.steady.to_event");
  if (st["settle_s"]) c.settle_s = r.number_in(st["settle_s"], "follow.steady.settle_s", 0, 1e6);
  if (f["gap_m"]) c.gap_m = r.number_in(f["gap_m"], "follow.gap_m", 0, 1e6);
  sc.follow = std::move(c);
}

/// `missions: [lib.so, ...]`: mission plug-in libraries, relative to the scenario's folder.
void parse_mission_libraries(const YAML::Node& root, const Reader& r, const std::string& base_dir, ScenarioConfig& sc) {
  if (!root["missions"]) return;
  const auto& list = root["missions"];
  if (!list.IsSequence()) r.fail(list, "missions", "expected a list of mission library files, e.g. [build/libmy_missions.so]");
  size_t i = 0;
  for (const auto& item : list) {
    const std::string field = "missions." + std::to_string(i++);
    std::string path = r.scalar(item, field);
    if (path.empty()) r.fail(item, field, "expected a file name");
    if (path[0] != '/') path = base_dir + path;
    sc.mission_libraries.push_back({path, r.where(item) + ": field '" + field + "'"});
  }
}

// fields are read in a fixed order, so the first error a file has is the one reported
ScenarioConfig parse_root(const YAML::Node& root, const Reader& r, const std::string& base_dir) {
  ScenarioConfig sc;
  sc.source_path = r.file();
  sc.base_dir = base_dir;
  if (!root.IsMap()) throw ConfigError(r.file() + ": the scenario must be a YAML mapping (name:, vehicles:, ...)");
  r.check_keys(root, "", {"name", "description", "seed", "duration_s", "stop_when_done", "home", "loop_rate_hz",
                          "telemetry_rate_hz", "network", "vehicles", "autopilot", "defaults", "signing_key", "missions",
                          "follow", "companion_failsafe", "ekf_warmup_s", "battery", "energy_model"});
  parse_identity(root, r, sc);
  parse_run_length(root, r, sc);
  parse_home(root, r, sc);
  parse_rates_and_signing(root, r, sc);
  parse_network(root, r, sc);
  parse_mission_libraries(root, r, base_dir, sc);
  const auto common = parse_common_autopilot(root, r, base_dir);
  if (root["companion_failsafe"])
    sc.companion_failsafe = parse_companion_failsafe(r, root["companion_failsafe"], "companion_failsafe", {});
  if (root["ekf_warmup_s"]) sc.ekf_warmup_s = r.number_in(root["ekf_warmup_s"], "ekf_warmup_s", 0, 3600);
  if (root["battery"]) sc.battery = parse_battery(r, root["battery"], "battery", {});
  parse_energy_model(root, r, sc);
  parse_vehicles(root, r, base_dir, common, sc);
  check_network_faults(sc);
  parse_follow(root, r, sc);
  return sc;
}

// Aliases make a YAML tree a graph: nine levels of nine aliases ("billion laughs") are 558 bytes that expand to 10^9
// nodes, and every walk over the tree (ours and yaml-cpp's) expands them. Far beyond any real scenario (a 6000-MAV
// list is ~100 000 nodes), the expansion is refused before anything walks it.
constexpr size_t kMaxYamlNodes = 1'000'000;

// Counts nodes as a walk would visit them (aliases expanded) and checks every scalar is UTF-8 (YAML 1.2 section
// 5.2: a stream is Unicode; yaml-cpp does not check, and the run's JSON summary could not be written).
void check_tree(const YAML::Node& n, const Reader& r, size_t& budget) {
  if (budget == 0) {
    throw ConfigError(r.where(n) + ": the scenario expands to more than " + std::to_string(kMaxYamlNodes) +
                      " YAML nodes (aliases of aliases?); skyweave reads at most that many");
  }
  --budget;
  if (n.IsScalar()) {
    if (const size_t bad = find_invalid_utf8(n.Scalar()); bad != std::string::npos)
      throw ConfigError(r.where(n) + ": '" + n.Scalar().substr(0, bad) + "...' is not valid UTF-8 (byte " +
                        std::to_string(bad + 1) + " of the value)");
  } else if (n.IsMap()) {
    for (const auto& kv : n) {
      check_tree(kv.first, r, budget);
      check_tree(kv.second, r, budget);
    }
  } else if (n.IsSequence()) {
    for (const auto& item : n) check_tree(item, r, budget);
  }
}

// yaml-cpp keeps the first of two equal keys without a word; YAML forbids them, and a silently ignored
// second `range_m:` is exactly the kind of typo users need to hear about.
void reject_duplicate_keys(const YAML::Node& n, const Reader& r, const std::string& path) {
  if (n.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : n) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
      const std::string field = path.empty() ? key : path + "." + key;
      if (!key.empty() && !seen.insert(key).second) r.fail(kv.first, field, "given twice in the same mapping");
      reject_duplicate_keys(kv.second, r, field);
    }
  } else if (n.IsSequence()) {
    size_t i = 0;
    for (const auto& item : n) reject_duplicate_keys(item, r, path + "." + std::to_string(i++));
  }
}

ScenarioConfig parse_node(YAML::Node root, const std::string& file, const std::string& base_dir,
                          const std::vector<Override>& overrides, std::optional<uint64_t> seed_override) {
  Reader r(file);
  size_t budget = kMaxYamlNodes;
  check_tree(root, r, budget);
  reject_duplicate_keys(root, r, "");  // before overrides, which address keys by name
  for (const auto& o : overrides) apply_override(root, o, file, r);
  ScenarioConfig sc = parse_root(root, r, base_dir);
  if (seed_override) sc.seed = *seed_override;
  return sc;
}

// Sees where the documents of a YAML stream start, building nothing.
class DocumentStarts final : public YAML::EventHandler {
 public:
  YAML::Mark last_start;
  void OnDocumentStart(const YAML::Mark& mark) override { last_start = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// The scenario's one YAML document; a second one ("---" then more) would otherwise be dropped without a word.
// (Not YAML::LoadAll: on some malformed streams it keeps producing empty documents until memory runs out.)
YAML::Node load_one_document(const std::string& text, const std::string& file) {
  try {
    YAML::Node root = YAML::Load(text);
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStarts starts;
    if (parser.HandleNextDocument(starts) && parser.HandleNextDocument(starts)) {
      throw ConfigError(file + ":" + std::to_string(starts.last_start.line + 1) +
                        ": a second YAML document; a scenario is one document (remove the '---' line and what "
                        "follows, or merge it into the first)");
    }
    return root;
  } catch (const YAML::Exception& e) {
    throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
}

}  // namespace

uint64_t parse_seed(const std::string& text) {
  // strtoull accepts "-1" (as 2^64-1) and saturates on overflow: both refused here
  const bool digits = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = digits ? std::strtoull(text.c_str(), &end, 10) : 0;
  if (!digits || errno == ERANGE || *end != '\0')
    throw ConfigError("expected an integer in [0, 18446744073709551615], got '" + text + "'");
  return v;
}

ScenarioConfig parse_scenario(const std::string& yaml_text, const std::string& name_for_errors,
                              const std::vector<Override>& overrides, std::optional<uint64_t> seed_override) {
  const YAML::Node root = load_one_document(yaml_text, name_for_errors);
  try {
    return parse_node(root, name_for_errors, "", overrides, seed_override);
  } catch (const YAML::Exception& e) {
    throw ConfigError(name_for_errors + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

ScenarioConfig load_scenario(const std::string& path, const std::vector<Override>& overrides,
                             std::optional<uint64_t> seed_override) {
  const std::string text = read_text_file(path, "scenario file");
  const auto slash = path.find_last_of('/');
  const std::string base_dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const YAML::Node root = load_one_document(text, path);
  try {
    return parse_node(root, path, base_dir, overrides, seed_override);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

bool ScenarioConfig::has_external_fc() const {
  return std::any_of(vehicles.begin(), vehicles.end(), [](const VehicleConfig& v) { return v.fc.external(); });
}

std::optional<std::array<uint8_t, 32>> parse_signing_key_hex(const std::string& hex) {
  if (hex.size() != 64) return std::nullopt;
  auto nibble = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  std::array<uint8_t, 32> key{};
  for (size_t i = 0; i < key.size(); ++i) {
    const int hi = nibble(hex[2 * i]), lo = nibble(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) return std::nullopt;
    key[i] = static_cast<uint8_t>(hi * 16 + lo);
  }
  return key;
}

std::vector<std::pair<std::string, double>> load_parm_file(const std::string& path) {
  return parse_parm_text(read_text_file(path, "parameter file"), path);
}

std::vector<std::pair<std::string, double>> parse_parm_text(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::vector<std::pair<std::string, double>> out;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::replace(line.begin(), line.end(), ',', ' ');
    std::replace(line.begin(), line.end(), '\t', ' ');
    std::istringstream ls(line);
    std::string name, value, extra;
    if (!(ls >> name)) continue;
    const std::string where = path + ":" + std::to_string(lineno);
    if (!(ls >> value)) throw ConfigError(where + ": parameter '" + name + "' has no value (expected NAME VALUE)");
    if (ls >> extra) throw ConfigError(where + ": parameter '" + name + "': unexpected text '" + extra + "'");
    char* end = nullptr;
    const double d = std::strtod(value.c_str(), &end);
    if (*end != '\0' || !std::isfinite(d)) throw ConfigError(where + ": parameter '" + name + "': '" + value + "' is not a number");
    for (char c : name)
      if (!(std::isupper(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_'))
        throw ConfigError(where + ": '" + name + "' is not an ArduPilot parameter name");
    if (const auto problem = autopilot::param_override_problem(name, d)) throw ConfigError(where + ": " + *problem);
    out.emplace_back(name, d);
  }
  return out;
}

}  // namespace skyweave::engine
