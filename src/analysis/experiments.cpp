#include "skyweave/analysis/experiments.hpp"

#include "csv_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <tuple>

namespace skyweave::analysis {
namespace {

std::string setting(const RunData& run, const std::string& key, const std::string& fallback) {
  auto it = run.network.find(key);
  return it == run.network.end() ? fallback : it->second;
}

/// The stop index a stop_begin / stop_end event carries: a whole non-negative number, or a ConfigError naming the
/// file and the event (std::stoi read "1x" as stop 1 and threw a bare std::invalid_argument at "x").
int stop_index(const RunData& run, const EventRow& e) {
  try {
    const int index = detail::integer<int>(e.detail, "detail");
    if (index < 0) throw ConfigError("column 'detail': a stop index is >= 0, got " + e.detail);
    return index;
  } catch (const ConfigError& err) {
    std::ostringstream at;
    at << e.time_s;
    throw ConfigError(run.dir + "/events.csv: " + e.event + " at " + at.str() + " s: " + err.what());
  }
}

std::FILE* open_out(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw ConfigError(path + ": cannot create output file");
  return f;
}

}  // namespace

std::vector<LinkStop> analyse_link(const RunData& run) {
  struct Interval {
    double begin = -1, end = -1;
  };
  std::map<int, Interval> stops;
  MavId sender = 0;
  std::string variant = "unicast";  // runs from before the link_variant event sent unicast
  for (const auto& e : run.events) {
    if (e.event == "link_variant") {
      variant = e.detail;
    } else if (e.event == "stop_begin") {
      stops[stop_index(run, e)].begin = e.time_s;
      sender = e.mav;
    } else if (e.event == "stop_end") {
      stops[stop_index(run, e)].end = e.time_s;
    }
  }
  if (stops.empty()) throw ConfigError(run.dir + "/events.csv: no stop_begin events (not a node-to-node run?)");
  std::vector<LinkStop> out;
  for (const auto& [index, iv] : stops) {
    LinkStop s;
    s.model = setting(run, "model", "range");
    // the PHY mode: the DSSS rate (Mb/s) for 802.11b, the radio's name for 802.15.4 (one rate only)
    s.rate = setting(run, "radio", "wifi") == "802.15.4" ? "802.15.4" : setting(run, "rate", "1");
    s.variant = variant;
    s.stop = index;
    double dist_sum = 0, rss_sum = 0;
    uint64_t rss_n = 0;
    const double end = iv.end < 0 ? run.sim_time_s : iv.end;
    for (const auto& p : run.packets) {
      if (p.src != sender || p.tx_time_s < iv.begin || p.tx_time_s >= end) continue;
      ++s.sent;
      dist_sum += p.distance_m;
      if (p.rx_time_s) ++s.received;
      if (p.rss_dbm) {
        rss_sum += *p.rss_dbm;
        ++rss_n;
      }
    }
    s.distance_m = s.sent ? dist_sum / static_cast<double>(s.sent) : 0.0;
    s.mean_rss_dbm = rss_n ? rss_sum / static_cast<double>(rss_n) : NAN;
    out.push_back(s);
  }
  return out;
}

void write_link_csv(const std::string& path, const std::vector<LinkStop>& rows) {
  std::FILE* f = open_out(path);
  std::fprintf(f, "model,rate,variant,stop,distance_m,mean_rss_dbm,sent,received,success\n");
  for (const auto& r : rows) {
    std::fprintf(f, "%s,%s,%s,%d,%.2f,", r.model.c_str(), r.rate.c_str(), r.variant.c_str(), r.stop, r.distance_m);
    if (!std::isnan(r.mean_rss_dbm)) std::fprintf(f, "%.2f", r.mean_rss_dbm);
    std::fprintf(f, ",%llu,%llu,%.4f\n", static_cast<unsigned long long>(r.sent), static_cast<unsigned long long>(r.received),
                 r.sent ? static_cast<double>(r.received) / static_cast<double>(r.sent) : 0.0);
  }
  std::fclose(f);
}

double rss_at_success_dbm(std::vector<LinkStop> rows, double share) {
  std::erase_if(rows, [](const LinkStop& r) { return r.sent == 0 || std::isnan(r.mean_rss_dbm); });
  std::sort(rows.begin(), rows.end(), [](const LinkStop& a, const LinkStop& b) { return a.mean_rss_dbm > b.mean_rss_dbm; });
  auto success = [](const LinkStop& r) { return static_cast<double>(r.received) / static_cast<double>(r.sent); };
  for (size_t i = 1; i < rows.size(); ++i) {
    const double a = success(rows[i - 1]), b = success(rows[i]);
    if (a >= share && b < share) {
      return rows[i - 1].mean_rss_dbm + (a - share) / (a - b) * (rows[i].mean_rss_dbm - rows[i - 1].mean_rss_dbm);
    }
  }
  return NAN;
}

namespace {

// Plain ns-3.37 802.11b (DsssErrorRateModel, noise over 20 MHz, NF 7 dB, no preamble gate), per-frame reception of
// the node-to-node probes' 93-byte frames (7 B payload + 22 B header + UDP/IP/LLC + MAC/FCS: 744 bits): the RSS at
// 50 % and 90 % frame success per DSSS rate, from ns-3's formulas (Proakis; Ferrari & Corazza; Pursley & Royster),
// checked against ns-3.37 broadcast runs (FixedRssLossModel, 200 frames per point)
struct Ns3Reference {
  const char* rate;
  double rss50_dbm, rss90_dbm;
};
constexpr Ns3Reference kNs3Broadcast[] = {{"1", -99.41, -98.27}, {"2", -95.07, -93.77}, {"5.5", -92.31, -91.13},
                                          {"11", -89.30, -88.12}};
// plain ns-3.37 (ns3::YansWifiPhy with ns3::DsssErrorRateModel, in scenarios/node-to-node.yaml's set-up) at 11 Mb/s
// and 45 m delivers 11 % of broadcast frames and 53 % of unicast packets with MAC retries (MaxSsrc 7)
constexpr double kNs3At45mBroadcast = 0.11, kNs3At45mUnicast = 0.53;

std::string dbm(double v) {
  if (std::isnan(v)) return "—";
  char buf[24];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

std::string link_fidelity_markdown(const std::vector<LinkStop>& rows) {
  // one curve per (variant, model, rate), rates in numeric order
  std::map<std::tuple<std::string, std::string, double, std::string>, std::vector<LinkStop>> curves;
  for (const auto& r : rows) curves[{r.variant, r.model, std::strtod(r.rate.c_str(), nullptr), r.rate}].push_back(r);
  std::string out =
      "| variant | model | rate (Mb/s) | 50 % RSS (dBm) | ns-3.37 50 % | Δ (dB) | 90 % RSS (dBm) | ns-3.37 90 % | Δ (dB) |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [key, curve] : curves) {
    const auto& [variant, model, rate_mb_s, rate] = key;
    (void)rate_mb_s;  // the order only
    const double r50 = rss_at_success_dbm(curve, 0.5), r90 = rss_at_success_dbm(curve, 0.9);
    double ref50 = NAN, ref90 = NAN;
    if (variant == "broadcast") {
      for (const auto& ref : kNs3Broadcast) {
        if (rate == ref.rate) {
          ref50 = ref.rss50_dbm;
          ref90 = ref.rss90_dbm;
        }
      }
    }
    out += "| " + variant + " | " + model + " | " + rate + " | " + dbm(r50) + " | " + dbm(ref50) + " | " +
           dbm(r50 - ref50) + " | " + dbm(r90) + " | " + dbm(ref90) + " | " + dbm(r90 - ref90) + " |\n";
  }
  out += "\n| variant | model | rate (Mb/s) | stop distance (m) | mean RSS (dBm) | success | plain ns-3.37 |\n"
         "|---|---|---|---|---|---|---|\n";
  for (const auto& [key, curve] : curves) {
    const auto& [variant, model, rate_mb_s, rate] = key;
    (void)rate_mb_s;  // the order only
    if (rate != "11" || curve.empty()) continue;
    const auto near = std::min_element(curve.begin(), curve.end(), [](const LinkStop& a, const LinkStop& b) {
      return std::fabs(a.distance_m - 45.0) < std::fabs(b.distance_m - 45.0);
    });
    if (std::fabs(near->distance_m - 45.0) > 0.5) continue;
    char line[256];
    std::snprintf(line, sizeof line, "| %s | %s | %s | %.2f | %s | %.3f | %.2f |\n", variant.c_str(), model.c_str(),
                  rate.c_str(), near->distance_m, dbm(near->mean_rss_dbm).c_str(),
                  static_cast<double>(near->received) / static_cast<double>(near->sent),
                  variant == "broadcast" ? kNs3At45mBroadcast : kNs3At45mUnicast);
    out += line;
  }
  return out;
}

EndToEnd analyse_end_to_end(const RunData& run, MavId src, MavId dst) {
  EndToEnd e;
  e.routing = setting(run, "routing", "none");
  double first = INFINITY, last = -INFINITY;
  uint64_t tx_bytes = 0, rx_bytes = 0;
  std::map<long, EndToEnd::Bin> bins;
  for (const auto& p : run.packets) {
    if (p.src != src || p.dst != dst) continue;
    ++e.sent;
    tx_bytes += p.size_bytes;
    first = std::min(first, p.tx_time_s);
    last = std::max(last, p.tx_time_s);
    auto& b = bins[static_cast<long>(std::floor(p.tx_time_s))];
    ++b.sent;
    if (p.rx_time_s) {
      ++e.received;
      rx_bytes += p.size_bytes;
      e.delays_s.push_back(*p.rx_time_s - p.tx_time_s);
      ++bins[static_cast<long>(std::floor(*p.rx_time_s))].received;
    } else {
      ++e.losses[{p.loss.empty() ? "unknown" : p.loss, p.lost_at}];
    }
  }
  if (e.sent == 0)
    throw ConfigError(run.dir + "/packets.csv: no packets from MAV " + std::to_string(src) + " to MAV " + std::to_string(dst));
  e.active_s = std::max(1.0, last - first + 1.0);
  e.app_tx_bytes_per_s = static_cast<double>(tx_bytes) / e.active_s;
  e.app_rx_bytes_per_s = static_cast<double>(rx_bytes) / e.active_s;
  for (const auto& t : run.traffic)
    if (t.mav == src) e.mac_tx_data_bytes_per_s = static_cast<double>(t.data_tx_bytes) / e.active_s;
  std::sort(e.delays_s.begin(), e.delays_s.end());
  for (auto& [sec, b] : bins) e.per_second.push_back({static_cast<double>(sec), b.sent, b.received});
  e.traffic = run.traffic;
  return e;
}

double EndToEnd::delay_quantile_s(double q) const {
  if (delays_s.empty()) return NAN;
  const double pos = q * static_cast<double>(delays_s.size() - 1);  // nearest rank below
  return delays_s[static_cast<size_t>(std::floor(pos))];
}

void write_end_to_end(const std::string& dir, const std::string& prefix, const EndToEnd& e) {
  std::FILE* f = open_out(dir + "/" + prefix + "throughput.csv");
  std::fprintf(f,
               "routing,active_s,sent,received,delivery_ratio,app_tx_bytes_per_s,app_rx_bytes_per_s,mac_tx_data_bytes_per_s,"
               "delay_p50_s,delay_p90_s,delay_p99_s\n");
  std::fprintf(f, "%s,%.1f,%llu,%llu,%.4f,%.2f,%.2f,%.2f", e.routing.c_str(), e.active_s,
               static_cast<unsigned long long>(e.sent), static_cast<unsigned long long>(e.received),
               static_cast<double>(e.received) / static_cast<double>(e.sent), e.app_tx_bytes_per_s, e.app_rx_bytes_per_s,
               e.mac_tx_data_bytes_per_s);
  for (double q : {0.5, 0.9, 0.99}) {
    std::fputc(',', f);
    if (!e.delays_s.empty()) std::fprintf(f, "%.6f", e.delay_quantile_s(q));
  }
  std::fputc('\n', f);
  std::fclose(f);

  f = open_out(dir + "/" + prefix + "timeseries.csv");
  std::fprintf(f, "time_s,sent,received,cumulative_sent,cumulative_received\n");
  uint64_t cs = 0, cr = 0;
  for (const auto& b : e.per_second) {
    cs += b.sent;
    cr += b.received;
    std::fprintf(f, "%.0f,%llu,%llu,%llu,%llu\n", b.t_s, static_cast<unsigned long long>(b.sent),
                 static_cast<unsigned long long>(b.received), static_cast<unsigned long long>(cs),
                 static_cast<unsigned long long>(cr));
  }
  std::fclose(f);

  f = open_out(dir + "/" + prefix + "overhead.csv");
  std::fprintf(f, "mav,data_tx_bytes,routing_tx_bytes,data_tx_packets,routing_tx_packets\n");
  for (const auto& t : e.traffic)
    std::fprintf(f, "%u,%llu,%llu,%llu,%llu\n", static_cast<unsigned>(t.mav), static_cast<unsigned long long>(t.data_tx_bytes),
                 static_cast<unsigned long long>(t.routing_tx_bytes), static_cast<unsigned long long>(t.data_tx_packets),
                 static_cast<unsigned long long>(t.routing_tx_packets));
  std::fclose(f);

  f = open_out(dir + "/" + prefix + "losses.csv");
  std::fprintf(f, "loss,lost_at,packets,share_of_sent\n");
  for (const auto& [key, n] : e.losses) {
    std::fprintf(f, "%s,", key.first.c_str());
    if (key.second != 0) std::fprintf(f, "%u", static_cast<unsigned>(key.second));
    std::fprintf(f, ",%llu,%.4f\n", static_cast<unsigned long long>(n), static_cast<double>(n) / static_cast<double>(e.sent));
  }
  std::fclose(f);

  // lost packets count as infinite delay: the CDF plateaus at the delivery ratio
  f = open_out(dir + "/" + prefix + "delay_cdf.csv");
  std::fprintf(f, "delay_s,cdf\n");
  const double n = static_cast<double>(e.sent);
  for (size_t i = 0; i < e.delays_s.size(); ++i) std::fprintf(f, "%.6f,%.6f\n", e.delays_s[i], static_cast<double>(i + 1) / n);
  std::fclose(f);
}

}  // namespace skyweave::analysis
