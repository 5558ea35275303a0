#include "skyweave/analysis/telemetry_data.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "csv_reader.hpp"
#include "skyweave/core/geo.hpp"

namespace skyweave::analysis {
namespace {

// Columns every telemetry.csv has that are not plotted as extra series (README "Outputs").
const std::set<std::string> kBaseColumns = {"time_s",   "mav",     "lat_deg", "lon_deg", "alt_m",   "rel_alt_m", "vn_m_s",
                                            "ve_m_s",   "vd_m_s",  "roll_deg", "pitch_deg", "yaw_deg", "mode",  "armed"};
constexpr std::initializer_list<const char*> kRequired = {"time_s", "mav",    "lat_deg", "lon_deg", "alt_m",
                                                          "rel_alt_m", "vn_m_s", "ve_m_s",  "vd_m_s"};

}  // namespace

Telemetry load_telemetry(const std::string& dir) {
  const std::string path = dir + "/telemetry.csv";
  Telemetry out;
  std::map<std::string, size_t> index;
  std::vector<std::pair<std::string, size_t>> extras;
  std::optional<LocalFrame> frame;
  size_t columns = 0;
  detail::read_csv(
      path, 1,
      [&](const std::vector<std::string>& header) {
        index = detail::column_index(header, kRequired, path);
        for (size_t i = 0; i < header.size(); ++i)
          if (!kBaseColumns.count(header[i])) {
            extras.emplace_back(header[i], i);
            out.extra_columns.push_back(header[i]);
          }
        columns = header.size();
      },
      [&](const std::vector<std::string>& c) {
        if (columns == 0) throw ConfigError("no header line");
        if (c.size() != columns)
          throw ConfigError("expected " + std::to_string(columns) + " columns, got " + std::to_string(c.size()));
        auto num = [&](const char* name) { return detail::number(c[index.at(name)], name); };
        const GeoPoint p{num("lat_deg"), num("lon_deg"), num("alt_m")};
        if (!frame) frame.emplace(p);
        const Vec3 ned = frame->to_ned(p);
        const MavId mav = detail::integer<MavId>(c[index.at("mav")], "mav");
        if (mav < 1) throw ConfigError("column 'mav': not a MAV id: '" + c[index.at("mav")] + "'");
        auto& track = out.mavs[mav];
        const double t = num("time_s");
        if (!track.t_s.empty() && t < track.t_s.back()) throw ConfigError("column 'time_s': goes back in time");
        track.t_s.push_back(t);
        track.north_m.push_back(ned.x());
        track.east_m.push_back(ned.y());
        track.rel_alt_m.push_back(num("rel_alt_m"));
        track.speed_m_s.push_back(std::sqrt(std::pow(num("vn_m_s"), 2) + std::pow(num("ve_m_s"), 2) + std::pow(num("vd_m_s"), 2)));
        for (const auto& [name, i] : extras) {
          // extra columns may be text (a state name) or empty; only numbers are kept, the rest as NaN
          double v = NAN;
          try {
            v = detail::number(c[i], name.c_str());
          } catch (const ConfigError&) {
          }
          track.extra[name].push_back(v);
        }
      });
  if (columns == 0) throw ConfigError(path + ": empty (no header line)");
  // an extra column with no number at all (a text column) is not a series
  std::erase_if(out.extra_columns, [&](const std::string& name) {
    for (const auto& [id, track] : out.mavs)
      if (std::any_of(track.extra.at(name).begin(), track.extra.at(name).end(), [](double v) { return !std::isnan(v); }))
        return false;
    for (auto& [id, track] : out.mavs) track.extra.erase(name);
    return true;
  });
  return out;
}

}  // namespace skyweave::analysis
