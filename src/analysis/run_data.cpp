#include "skyweave/analysis/run_data.hpp"

#include "csv_reader.hpp"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace skyweave::analysis {
namespace {

template <class F>
void read_csv(const std::string& path, size_t min_columns, F&& on_row, bool required = true) {
  detail::read_csv(path, min_columns, [](const std::vector<std::string>&) {}, on_row, required);
}

std::optional<double> opt_double(const std::string& s) {
  if (s.empty()) return std::nullopt;
  return std::stod(s);
}

}  // namespace

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(std::move(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(std::move(cur));
  return out;
}

RunData load_run(const std::string& dir) {
  RunData r;
  r.dir = dir;
  {
    const std::string path = dir + "/summary.json";
    std::ifstream in(path);
    if (!in) throw ConfigError(path + ": cannot open (is this a finished skyweave run folder?)");
    try {
      const auto j = nlohmann::json::parse(in);
      r.scenario = j.value("scenario", "");
      r.sim_time_s = j.value("sim_time_s", 0.0);
      if (j.contains("network"))
        for (const auto& [k, v] : j["network"].items()) r.network[k] = v.get<std::string>();
    } catch (const nlohmann::json::exception& e) {
      throw ConfigError(path + ": malformed JSON: " + e.what());
    }
  }
  read_csv(dir + "/events.csv", 4, [&](const std::vector<std::string>& c) {
    r.events.push_back({std::stod(c[0]), static_cast<MavId>(std::stoul(c[1])), c[2], c[3]});
  });
  read_csv(dir + "/packets.csv", 8, [&](const std::vector<std::string>& c) {
    PacketRow p;
    p.packet_id = std::stoull(c[0]);
    p.src = static_cast<MavId>(std::stoul(c[1]));
    p.dst = static_cast<MavId>(std::stoul(c[2]));
    p.size_bytes = std::stoul(c[3]);
    p.tx_time_s = std::stod(c[4]);
    p.rx_time_s = opt_double(c[5]);
    p.distance_m = c[7].empty() ? NAN : std::stod(c[7]);
    if (c.size() > 8) p.rss_dbm = opt_double(c[8]);
    if (c.size() > 10 && !c[10].empty()) p.hops = std::stoi(c[10]);
    if (c.size() > 11) p.loss = c[11];
    if (c.size() > 12 && !c[12].empty()) p.lost_at = static_cast<MavId>(std::stoul(c[12]));
    r.packets.push_back(p);
  });
  read_csv(
      dir + "/traffic.csv", 5,
      [&](const std::vector<std::string>& c) {
        r.traffic.push_back({static_cast<MavId>(std::stoul(c[0])), std::stoull(c[1]), std::stoull(c[2]), std::stoull(c[3]),
                             std::stoull(c[4])});
      },
      false);
  return r;
}

std::vector<TelemetrySample> load_telemetry_rows(const std::string& dir) {
  std::vector<TelemetrySample> rows;
  // by column name: telemetry.csv gains columns over time (the energy model added five at its end)
  std::map<std::string, size_t> at;
  detail::read_csv(
      dir + "/telemetry.csv", 14,
      [&](const std::vector<std::string>& header) {
        at = detail::column_index(
            header, {"time_s", "mav", "lat_deg", "lon_deg", "rel_alt_m", "vn_m_s", "ve_m_s", "vd_m_s", "mode", "armed"},
            dir + "/telemetry.csv");
      },
      [&](const std::vector<std::string>& c) {
        auto col = [&](const char* name) -> const std::string& { return c.at(at.at(name)); };
        TelemetrySample t;
        t.time_s = std::stod(col("time_s"));
        t.mav = static_cast<MavId>(std::stoul(col("mav")));
        t.lat_deg = std::stod(col("lat_deg"));
        t.lon_deg = std::stod(col("lon_deg"));
        t.rel_alt_m = std::stod(col("rel_alt_m"));
        t.vn_m_s = std::stod(col("vn_m_s"));
        t.ve_m_s = std::stod(col("ve_m_s"));
        t.vd_m_s = std::stod(col("vd_m_s"));
        t.mode = col("mode");
        t.armed = col("armed") == "1";
        if (at.count("battery_v") && !col("battery_v").empty()) t.battery_v = std::stod(col("battery_v"));
        rows.push_back(std::move(t));
      });
  return rows;
}

}  // namespace skyweave::analysis
