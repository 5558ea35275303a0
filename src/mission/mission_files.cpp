// Format detection and file I/O for mission files.
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "skyweave/core/settings.hpp"
#include "skyweave/core/text_file.hpp"
#include "skyweave/mission/mission_files.hpp"

namespace skyweave::mission {

MissionPlan parse_mission_text(std::string_view text, const std::string& source) {
  std::string_view t = text;
  if (t.substr(0, 3) == "\xEF\xBB\xBF") t.remove_prefix(3);
  while (!t.empty() && (t.front() == ' ' || t.front() == '\t' || t.front() == '\r' || t.front() == '\n'))
    t.remove_prefix(1);
  if (t.substr(0, 7) == "QGC WPL") return parse_waypoints(text, source);
  if (!t.empty() && t.front() == '{') return parse_qgc_plan(text, source);
  throw ConfigError(source + ":1: not a mission file: expected a QGroundControl .plan (JSON) or a 'QGC WPL 110' "
                             ".waypoints file");
}

MissionPlan read_mission_file(const std::string& path) {
  return parse_mission_text(read_text_file(path, "mission file"), path);
}

namespace {
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

void write_mission_file(const MissionPlan& plan, const std::string& path) {
  std::string text;
  if (ends_with(path, ".plan")) text = format_qgc_plan(plan);
  else if (ends_with(path, ".waypoints") || ends_with(path, ".txt")) text = format_waypoints(plan);
  else throw ConfigError(path + ": unknown mission file extension (use .plan or .waypoints)");
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw ConfigError(path + ": cannot create mission file: " + std::strerror(errno));
  out << text;
  out.close();
  if (!out) throw ConfigError(path + ": cannot write mission file");
}

}  // namespace skyweave::mission
