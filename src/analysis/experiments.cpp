#include "skyweave/analysis/experiments.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace skyweave::analysis {
namespace {

std::string setting(const RunData& run, const std::string& key, const std::string& fallback) {
  auto it = run.network.find(key);
  return it == run.network.end() ? fallback : it->second;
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
  for (const auto& e : run.events) {
    if (e.event == "stop_begin") {
      stops[std::stoi(e.detail)].begin = e.time_s;
      sender = e.mav;
    } else if (e.event == "stop_end") {
      stops[std::stoi(e.detail)].end = e.time_s;
    }
  }
  if (stops.empty()) throw ConfigError(run.dir + "/events.csv: no stop_begin events (not a node-to-node run?)");
  std::vector<LinkStop> out;
  for (const auto& [index, iv] : stops) {
    LinkStop s;
    s.model = setting(run, "model", "range");
    // the PHY mode: the DSSS rate (Mb/s) for 802.11b, the radio's name for 802.15.4 (one rate only)
    s.rate = setting(run, "radio", "wifi") == "802.15.4" ? "802.15.4" : setting(run, "rate", "1");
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
  std::fprintf(f, "model,rate,stop,distance_m,mean_rss_dbm,sent,received,success\n");
  for (const auto& r : rows) {
    std::fprintf(f, "%s,%s,%d,%.2f,", r.model.c_str(), r.rate.c_str(), r.stop, r.distance_m);
    if (!std::isnan(r.mean_rss_dbm)) std::fprintf(f, "%.2f", r.mean_rss_dbm);
    std::fprintf(f, ",%llu,%llu,%.4f\n", static_cast<unsigned long long>(r.sent), static_cast<unsigned long long>(r.received),
                 r.sent ? static_cast<double>(r.received) / static_cast<double>(r.sent) : 0.0);
  }
  std::fclose(f);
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
