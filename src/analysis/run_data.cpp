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
    r.events.push_back({detail::number(c[0], "time_s"), detail::integer<MavId>(c[1], "mav"), c[2], c[3]});
  });
  read_csv(dir + "/packets.csv", 8, [&](const std::vector<std::string>& c) {
    PacketRow p;
    p.packet_id = detail::integer<uint64_t>(c[0], "packet_id");
    p.src = detail::integer<MavId>(c[1], "src");
    p.dst = detail::integer<MavId>(c[2], "dst");
    p.size_bytes = detail::integer<decltype(p.size_bytes)>(c[3], "size_bytes");
    p.tx_time_s = detail::number(c[4], "tx_time_s");
    p.rx_time_s = detail::optional_number(c[5], "rx_time_s");
    p.distance_m = detail::optional_number(c[7], "distance_m").value_or(NAN);
    if (c.size() > 8) p.rss_dbm = detail::optional_number(c[8], "rss_dbm");
    if (c.size() > 10 && !c[10].empty()) p.hops = detail::integer<int>(c[10], "hops");
    if (c.size() > 11) p.loss = c[11];
    if (c.size() > 12 && !c[12].empty()) p.lost_at = detail::integer<MavId>(c[12], "lost_at");
    r.packets.push_back(p);
  });
  read_csv(
      dir + "/traffic.csv", 5,
      [&](const std::vector<std::string>& c) {
        r.traffic.push_back({detail::integer<MavId>(c[0], "mav"), detail::integer<uint64_t>(c[1], "data_tx_bytes"),
                             detail::integer<uint64_t>(c[2], "routing_tx_bytes"),
                             detail::integer<uint64_t>(c[3], "data_tx_packets"),
                             detail::integer<uint64_t>(c[4], "routing_tx_packets")});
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
        auto num = [&](const char* name) { return detail::number(col(name), name); };
        t.time_s = num("time_s");
        t.mav = detail::integer<MavId>(col("mav"), "mav");
        t.lat_deg = num("lat_deg");
        t.lon_deg = num("lon_deg");
        t.rel_alt_m = num("rel_alt_m");
        t.vn_m_s = num("vn_m_s");
        t.ve_m_s = num("ve_m_s");
        t.vd_m_s = num("vd_m_s");
        t.mode = col("mode");
        t.armed = col("armed") == "1";
        if (at.count("battery_v") && !col("battery_v").empty()) t.battery_v = num("battery_v");
        rows.push_back(std::move(t));
      });
  return rows;
}

}  // namespace skyweave::analysis
