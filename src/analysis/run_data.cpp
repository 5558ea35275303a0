#include "skyweave/analysis/run_data.hpp"

#include "csv_reader.hpp"

#include <cmath>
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
  // time_s,mav,lat_deg,lon_deg,alt_m,rel_alt_m,vn_m_s,ve_m_s,vd_m_s,roll_deg,pitch_deg,yaw_deg,mode,armed
  read_csv(dir + "/telemetry.csv", 14, [&](const std::vector<std::string>& c) {
    TelemetrySample t;
    t.time_s = std::stod(c[0]);
    t.mav = static_cast<MavId>(std::stoul(c[1]));
    t.lat_deg = std::stod(c[2]);
    t.lon_deg = std::stod(c[3]);
    t.rel_alt_m = std::stod(c[5]);
    t.vn_m_s = std::stod(c[6]);
    t.ve_m_s = std::stod(c[7]);
    t.vd_m_s = std::stod(c[8]);
    t.mode = c[12];
    t.armed = c[13] == "1";
    rows.push_back(std::move(t));
  });
  return rows;
}

}  // namespace skyweave::analysis
