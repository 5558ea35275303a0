// "QGC WPL 110" plain-text missions (mavlink.io/en/file_formats): a header line, then one item per line,
// line 0 (the first item) being home as ArduPilot stores it.
#include <cmath>
#include <vector>

#include "number_text.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/mission/mission_files.hpp"

namespace skyweave::mission {
namespace {

constexpr const char* kColumns[12] = {"seq", "current", "frame", "command", "param1", "param2",
                                      "param3", "param4", "latitude/x", "longitude/y", "altitude/z",
                                      "autocontinue"};

std::vector<std::string_view> split_fields(std::string_view line) {
  // tab-separated by the format; runs of spaces are accepted too (hand-edited files)
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == '\t' || line[i] == ' ')) ++i;
    const size_t start = i;
    while (i < line.size() && line[i] != '\t' && line[i] != ' ') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

class WaypointsReader {
 public:
  WaypointsReader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(int line, const std::string& problem) const {
    throw ConfigError(source_ + ":" + std::to_string(line) + ": " + problem);
  }

  [[noreturn]] void fail_field(int line, size_t column, std::string_view text, const std::string& expected) const {
    fail(line, std::string("field '") + kColumns[column] + "' (column " + std::to_string(column + 1) + "): expected " +
                   expected + ", got '" + std::string(text) + "'");
  }

  long long integer(int line, const std::vector<std::string_view>& f, size_t column, long long lo, long long hi) const {
    long long v = 0;
    if (!detail::parse_int(f[column], v) || v < lo || v > hi)
      fail_field(line, column, f[column], "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }

  double real(int line, const std::vector<std::string_view>& f, size_t column) const {
    double v = 0;
    if (!detail::parse_double(f[column], v)) fail_field(line, column, f[column], "a number");
    return v;
  }

  // MISSION_ITEM_INT carries param1..4 and z as 32-bit floats: a larger value would become infinity, silently.
  float single(int line, const std::vector<std::string_view>& f, size_t column) const {
    const double v = real(line, f, column);
    if (!detail::fits_float(v)) fail_field(line, column, f[column], "a number that fits a 32-bit float (|x| <= 3.4e38)");
    return static_cast<float>(v);
  }

  MissionItem item(int line, std::string_view text, size_t expected_seq) const {
    const std::vector<std::string_view> f = split_fields(text);
    if (f.size() != 12)
      fail(line, "expected 12 tab-separated fields (seq current frame command param1..4 lat lon alt autocontinue), found " +
                     std::to_string(f.size()));
    MissionItem it;
    it.seq = static_cast<uint16_t>(integer(line, f, 0, 0, 65535));
    if (it.seq != expected_seq)
      fail(line, "seq " + std::to_string(it.seq) + " out of order (expected " + std::to_string(expected_seq) + ")");
    it.current = static_cast<uint8_t>(integer(line, f, 1, 0, 255));
    it.frame = static_cast<uint8_t>(integer(line, f, 2, 0, 255));
    it.command = static_cast<uint16_t>(integer(line, f, 3, 0, 65535));
    it.param1 = single(line, f, 4);
    it.param2 = single(line, f, 5);
    it.param3 = single(line, f, 6);
    it.param4 = single(line, f, 7);
    const double lat = real(line, f, 8);
    const double lon = real(line, f, 9);
    it.z = single(line, f, 10);
    it.autocontinue = static_cast<uint8_t>(integer(line, f, 11, 0, 255));
    // Line 0 is the home position whatever its frame says (Mission Planner writes it; ArduPilot's AP_Mission
    // stores command 0 as home), and a .plan keeps it as plannedHomePosition: it must be a latitude/longitude.
    const bool home = expected_seq == 0;
    if (home || (is_global_frame(it.frame) && xy_scale(it.frame, it.command) == 1e7)) {
      const std::string what = home ? " (line 0 is the home position)" : "";
      if (std::abs(lat) > 90.0) fail_field(line, 8, f[8], "a latitude in [-90, 90]" + what);
      if (std::abs(lon) > 180.0) fail_field(line, 9, f[9], "a longitude in [-180, 180]" + what);
    }
    // A waypoint's "nan" is MISSION_ITEM_INT's unset x/y (INT32_MAX); home has no unset form (a .plan's
    // plannedHomePosition is three numbers).
    if (home && std::isnan(lat)) fail_field(line, 8, f[8], "a latitude in [-90, 90] (line 0 is the home position)");
    if (home && std::isnan(lon)) fail_field(line, 9, f[9], "a longitude in [-180, 180] (line 0 is the home position)");
    if (home && std::isnan(it.z)) fail_field(line, 10, f[10], "an altitude (line 0 is the home position)");
    if (!it.set_param5(lat)) fail_field(line, 8, f[8], "a value that fits MISSION_ITEM_INT.x");
    if (!it.set_param6(lon)) fail_field(line, 9, f[9], "a value that fits MISSION_ITEM_INT.y");
    return it;
  }

 private:
  const std::string& source_;
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  return s;
}

}  // namespace

MissionPlan parse_waypoints(std::string_view text, const std::string& source) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  const WaypointsReader reader(source);
  MissionPlan plan;
  int line_no = 0;
  bool header = false;
  while (!text.empty()) {
    const size_t nl = text.find('\n');
    const std::string_view raw = text.substr(0, nl);
    text.remove_prefix(nl == std::string_view::npos ? text.size() : nl + 1);
    ++line_no;
    const std::string_view line = trim(raw);
    if (!header) {
      const std::vector<std::string_view> h = split_fields(line);
      if (h.size() < 2 || h[0] != "QGC" || h[1] != "WPL")
        reader.fail(line_no, "not a QGC WPL file: the first line must be 'QGC WPL 110'");
      if (h.size() != 3 || h[2] != "110")
        reader.fail(line_no, "unsupported header '" + std::string(line) + "' (only 'QGC WPL 110')");
      header = true;
      continue;
    }
    if (line.empty()) continue;
    plan.items.push_back(reader.item(line_no, line, plan.items.size()));
  }
  if (!header) reader.fail(1, "empty file: expected 'QGC WPL 110' and a home line");
  if (plan.items.empty()) reader.fail(line_no, "no items: line 0 (home) is missing");
  return plan;
}

std::string format_waypoints(const MissionPlan& plan) {
  std::string out = "QGC WPL 110\n";
  for (const MissionItem& it : plan.items) {
    const std::string fields[12] = {std::to_string(it.seq),       std::to_string(it.current),
                                    std::to_string(it.frame),     std::to_string(it.command),
                                    detail::format_float(it.param1), detail::format_float(it.param2),
                                    detail::format_float(it.param3), detail::format_float(it.param4),
                                    detail::format_double(it.param5()), detail::format_double(it.param6()),
                                    detail::format_float(it.z),   std::to_string(it.autocontinue)};
    for (size_t i = 0; i < 12; ++i) {
      out += fields[i];
      out += i + 1 < 12 ? '\t' : '\n';
    }
  }
  return out;
}

}  // namespace skyweave::mission
