#include "skyweave/analysis/report_data.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "skyweave/analysis/experiments.hpp"
#include "skyweave/core/assert.hpp"

namespace skyweave::analysis {
namespace {

using nlohmann::json;

// Per-MAV series share one budget of points per plotted quantity, so the page's size grows with the run's length
// only up to a bound: 1000 MAVs get 120 points each, a few MAVs 600.
constexpr size_t kPointsPerQuantity = 120'000;
constexpr size_t kMaxPointsPerMav = 600, kMinPointsPerMav = 40;
constexpr size_t kBandBins = 300;      // time bins of the swarm's bands
constexpr size_t kCdfPoints = 600;     // delay CDF points
constexpr size_t kTimeBins = 600;      // delivery over time: at most this many bins

// Two decimals keep the JSON short: telemetry is at most 100 Hz (0.01 s) and plots need no finer metres.
double round2(double v) { return std::round(v * 100.0) / 100.0; }

json rounded(const std::vector<double>& v, const std::vector<size_t>& keep) {
  json a = json::array();
  for (size_t i : keep) a.push_back(std::isnan(v[i]) ? json(nullptr) : json(round2(v[i])));
  return a;
}

size_t points_per_mav(size_t mavs) {
  return std::clamp(kPointsPerQuantity / std::max<size_t>(mavs, 1), kMinPointsPerMav, kMaxPointsPerMav);
}

// Nearest-rank quantile of a sorted, non-empty vector.
double quantile(const std::vector<double>& sorted, double q) {
  return sorted[static_cast<size_t>(std::floor(q * static_cast<double>(sorted.size() - 1) + 0.5))];
}

// The swarm's spread over time: in each time bin, min and max over every sample of every MAV (no extreme is lost)
// and the 10th, 50th and 90th percentiles over the MAVs' means in the bin.
json swarm_band(const Telemetry& tel, const std::function<const std::vector<double>&(const MavTrack&)>& field,
                double end_s) {
  const double width = std::max(end_s, 1e-9) / static_cast<double>(kBandBins);
  struct Bin {
    double lo = INFINITY, hi = -INFINITY;
    std::vector<double> means;
  };
  std::vector<Bin> bins(kBandBins);
  for (const auto& [id, track] : tel.mavs) {
    const auto& v = field(track);
    std::vector<double> sum(kBandBins, 0.0);
    std::vector<size_t> n(kBandBins, 0);
    for (size_t i = 0; i < v.size(); ++i) {
      if (std::isnan(v[i])) continue;
      const size_t b = std::min(kBandBins - 1, static_cast<size_t>(track.t_s[i] / width));
      bins[b].lo = std::min(bins[b].lo, v[i]);
      bins[b].hi = std::max(bins[b].hi, v[i]);
      sum[b] += v[i];
      ++n[b];
    }
    for (size_t b = 0; b < kBandBins; ++b)
      if (n[b]) bins[b].means.push_back(sum[b] / static_cast<double>(n[b]));
  }
  json t = json::array(), lo = json::array(), p10 = json::array(), med = json::array(), p90 = json::array(),
       hi = json::array();
  for (size_t b = 0; b < kBandBins; ++b) {
    auto& m = bins[b].means;
    if (m.empty()) continue;
    std::sort(m.begin(), m.end());
    t.push_back(round2((static_cast<double>(b) + 0.5) * width));
    lo.push_back(round2(bins[b].lo));
    hi.push_back(round2(bins[b].hi));
    p10.push_back(round2(quantile(m, 0.1)));
    med.push_back(round2(quantile(m, 0.5)));
    p90.push_back(round2(quantile(m, 0.9)));
  }
  return {{"t", t}, {"min", lo}, {"p10", p10}, {"median", med}, {"p90", p90}, {"max", hi}};
}

// One quantity over time for every MAV (thinned, extremes kept) and the swarm's band.
json quantity(const Telemetry& tel, const std::string& name, const std::string& label,
              const std::function<const std::vector<double>&(const MavTrack&)>& field, double end_s) {
  json per_mav = json::array();
  const size_t max_points = points_per_mav(tel.mavs.size());
  for (const auto& [id, track] : tel.mavs) {
    const auto keep = keep_extremes(field(track), max_points);
    per_mav.push_back({{"t", rounded(track.t_s, keep)}, {"v", rounded(field(track), keep)}});
  }
  return {{"name", name}, {"label", label}, {"mavs", per_mav}, {"band", swarm_band(tel, field, end_s)}};
}

// Paths on the east/north plane: thinned keeping each run's easternmost, westernmost, northernmost and southernmost
// points, so a path's extent survives.
json paths(const Telemetry& tel) {
  json out = json::array();
  const size_t max_points = points_per_mav(tel.mavs.size());
  for (const auto& [id, track] : tel.mavs) {
    auto keep = keep_extremes(track.east_m, max_points / 2);
    const auto north = keep_extremes(track.north_m, max_points / 2);
    keep.insert(keep.end(), north.begin(), north.end());
    std::sort(keep.begin(), keep.end());
    keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
    out.push_back({{"east", rounded(track.east_m, keep)}, {"north", rounded(track.north_m, keep)}});
  }
  return out;
}

json events(const RunData& run) {
  std::map<std::string, size_t> type_index;
  json types = json::array(), t = json::array(), mav = json::array(), type = json::array(), detail = json::array();
  for (const auto& e : run.events) {
    auto [it, added] = type_index.emplace(e.event, type_index.size());
    if (added) types.push_back(e.event);
    t.push_back(e.time_s);
    mav.push_back(e.mav);
    type.push_back(it->second);
    detail.push_back(e.detail);
  }
  return {{"types", types}, {"t", t}, {"mav", mav}, {"type", type}, {"detail", detail}};
}

json bins_json(const DeliveryBins& b) {
  json ratio = json::array();
  for (size_t i = 0; i < b.center.size(); ++i)
    ratio.push_back(b.sent[i] ? round2(100.0 * static_cast<double>(b.delivered[i]) / static_cast<double>(b.sent[i])) / 100.0
                              : 0.0);
  json c = json::array();
  for (double x : b.center) c.push_back(round2(x));
  return {{"x", c}, {"sent", b.sent}, {"delivered", b.delivered}, {"ratio", ratio}, {"unbinned", b.unbinned}};
}

// A bin width giving about `bins` bins over [lo, hi], rounded to 1, 2 or 5 times a power of ten.
double nice_width(double lo, double hi, double bins) {
  const double raw = std::max((hi - lo) / bins, 1e-6);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (raw <= m * p) return m * p;
  return 10.0 * p;
}

json network(const RunData& run) {
  if (run.packets.empty()) return nullptr;
  double dmax = 0, rmin = INFINITY, rmax = -INFINITY, tmax = 0;
  for (const auto& p : run.packets) {
    if (!std::isnan(p.distance_m)) dmax = std::max(dmax, p.distance_m);
    if (p.rss_dbm) rmin = std::min(rmin, *p.rss_dbm), rmax = std::max(rmax, *p.rss_dbm);
    tmax = std::max(tmax, p.tx_time_s);
  }
  json net;
  net["by_distance"] = bins_json(delivery_bins(
      run.packets, [](const PacketRow& p) { return p.distance_m; }, nice_width(0, dmax, 40)));
  if (rmin <= rmax)
    net["by_rss"] = bins_json(delivery_bins(
        run.packets, [](const PacketRow& p) { return p.rss_dbm ? *p.rss_dbm : NAN; }, std::max(1.0, nice_width(rmin, rmax, 40))));
  net["over_time"] = bins_json(delivery_bins(
      run.packets, [](const PacketRow& p) { return p.tx_time_s; },
      std::max(1.0, nice_width(0, std::max(tmax, run.sim_time_s), kTimeBins))));
  const auto cdf = delay_cdf(run.packets, kCdfPoints);
  json delay = json::array();
  for (double d : cdf.delay_s) delay.push_back(std::round(d * 1e6) / 1e6);  // microseconds: hop delays are sub-ms
  json frac = json::array();
  for (double f : cdf.fraction) frac.push_back(std::round(f * 1e5) / 1e5);
  net["delay_cdf"] = {{"delay_s", delay}, {"fraction", frac}, {"sent", cdf.sent}, {"delivered", cdf.delivered}};
  std::map<std::string, uint64_t> losses;
  for (const auto& p : run.packets)
    if (!p.rx_time_s) ++losses[p.loss.empty() ? "unknown" : p.loss];
  json reasons = json::array(), counts = json::array();
  for (const auto& [reason, n] : losses) reasons.push_back(reason), counts.push_back(n);
  net["losses"] = {{"reason", reasons}, {"packets", counts}};
  json mav = json::array(), sent = json::array(), received = json::array(), data_b = json::array(), routing_b = json::array(),
       data_p = json::array(), routing_p = json::array();
  bool has_air = false;
  for (const auto& m : per_mav_traffic(run)) {
    mav.push_back(m.mav);
    sent.push_back(m.app_sent);
    received.push_back(m.app_received);
    data_b.push_back(m.data_tx_bytes);
    routing_b.push_back(m.routing_tx_bytes);
    data_p.push_back(m.data_tx_packets);
    routing_p.push_back(m.routing_tx_packets);
    has_air = has_air || m.has_air;
  }
  net["traffic"] = {{"mav", mav},           {"app_sent", sent},          {"app_received", received},
                    {"has_air", has_air},    {"data_tx_bytes", data_b},   {"routing_tx_bytes", routing_b},
                    {"data_tx_packets", data_p}, {"routing_tx_packets", routing_p}};
  // node-to-node runs log their stops: the paper's packets received vs distance and RSS per stop
  if (std::any_of(run.events.begin(), run.events.end(), [](const EventRow& e) { return e.event == "stop_begin"; })) {
    json d = json::array(), r = json::array(), s = json::array(), rx = json::array();
    for (const auto& stop : analyse_link(run)) {
      d.push_back(round2(stop.distance_m));
      r.push_back(std::isnan(stop.mean_rss_dbm) ? json(nullptr) : json(round2(stop.mean_rss_dbm)));
      s.push_back(stop.sent);
      rx.push_back(stop.received);
    }
    net["stops"] = {{"distance_m", d}, {"mean_rss_dbm", r}, {"sent", s}, {"received", rx}};
  }
  return net;
}

}  // namespace

std::vector<size_t> keep_extremes(const std::vector<double>& v, size_t max_points) {
  SKYWEAVE_ASSERT(max_points >= 4, "keep_extremes needs room for first, last and one bucket");
  std::vector<size_t> keep;
  if (v.size() <= max_points) {
    for (size_t i = 0; i < v.size(); ++i) keep.push_back(i);
    return keep;
  }
  const size_t buckets = (max_points - 2) / 2;
  const size_t inner = v.size() - 2;  // indices 1 .. size-2
  keep.push_back(0);
  for (size_t b = 0; b < buckets; ++b) {
    const size_t begin = 1 + b * inner / buckets, end = 1 + (b + 1) * inner / buckets;
    size_t lo = end, hi = end;
    for (size_t i = begin; i < end; ++i) {
      if (std::isnan(v[i])) continue;
      if (lo == end || v[i] < v[lo]) lo = i;
      if (hi == end || v[i] > v[hi]) hi = i;
    }
    if (lo == end) {  // all NaN: keep the run's first point so the gap shows
      keep.push_back(begin);
      continue;
    }
    keep.push_back(std::min(lo, hi));
    if (lo != hi) keep.push_back(std::max(lo, hi));
  }
  keep.push_back(v.size() - 1);
  return keep;
}

DelayCdf delay_cdf(const std::vector<PacketRow>& packets, size_t max_points) {
  SKYWEAVE_ASSERT(max_points >= 2, "a delay CDF needs two points");
  DelayCdf out;
  std::vector<double> delays;
  for (const auto& p : packets) {
    ++out.sent;
    if (p.rx_time_s) delays.push_back(*p.rx_time_s - p.tx_time_s);
  }
  out.delivered = delays.size();
  std::sort(delays.begin(), delays.end());
  const size_t n = delays.size();
  const size_t step = n <= max_points ? 1 : (n + max_points - 2) / (max_points - 1);
  for (size_t i = 0; i < n; i += step) {
    // i + 1 packets of all those sent arrived within delays[i]
    out.delay_s.push_back(delays[i]);
    out.fraction.push_back(static_cast<double>(i + 1) / static_cast<double>(out.sent));
  }
  if (n && out.delay_s.size() && (n - 1) % step != 0) {
    out.delay_s.push_back(delays[n - 1]);
    out.fraction.push_back(static_cast<double>(n) / static_cast<double>(out.sent));
  }
  return out;
}

std::vector<MavTraffic> per_mav_traffic(const RunData& run) {
  std::map<MavId, MavTraffic> by_mav;
  auto at = [&](MavId id) -> MavTraffic& {
    auto& m = by_mav[id];
    m.mav = id;
    return m;
  };
  // a broadcast is one row per intended receiver: its sender sent it once (counted by distinct packet id below)
  std::map<std::pair<MavId, uint64_t>, size_t> size_of;
  for (const auto& p : run.packets) {
    size_of[{p.src, p.packet_id}] = p.size_bytes;
    if (p.rx_time_s) {
      auto& dst = at(p.dst);
      ++dst.app_received;
      dst.app_received_bytes += p.size_bytes;
    }
  }
  for (const auto& [key, bytes] : size_of) {
    auto& m = at(key.first);
    ++m.app_sent;
    m.app_sent_bytes += bytes;
  }
  for (const auto& t : run.traffic) {
    auto& m = at(t.mav);
    m.has_air = true;
    m.data_tx_bytes = t.data_tx_bytes;
    m.routing_tx_bytes = t.routing_tx_bytes;
    m.data_tx_packets = t.data_tx_packets;
    m.routing_tx_packets = t.routing_tx_packets;
  }
  std::vector<MavTraffic> out;
  for (auto& [id, m] : by_mav) out.push_back(m);
  return out;
}

DeliveryBins delivery_bins(const std::vector<PacketRow>& packets, const std::function<double(const PacketRow&)>& value,
                           double width) {
  SKYWEAVE_ASSERT(width > 0, "delivery bins need a positive width");
  DeliveryBins out;
  double lo = INFINITY;
  for (const auto& p : packets) {
    const double v = value(p);
    if (!std::isnan(v)) lo = std::min(lo, v);
  }
  const double start = std::isinf(lo) ? 0.0 : std::floor(lo / width) * width;
  std::map<long, std::pair<uint64_t, uint64_t>> bins;
  for (const auto& p : packets) {
    const double v = value(p);
    if (std::isnan(v)) {
      ++out.unbinned;
      continue;
    }
    auto& b = bins[static_cast<long>(std::floor((v - start) / width))];
    ++b.first;
    if (p.rx_time_s) ++b.second;
  }
  for (const auto& [i, b] : bins) {
    out.center.push_back(start + (static_cast<double>(i) + 0.5) * width);
    out.sent.push_back(b.first);
    out.delivered.push_back(b.second);
  }
  return out;
}

std::string report_json(const RunData& run, const Telemetry& telemetry) {
  double end_s = run.sim_time_s;
  for (const auto& [id, track] : telemetry.mavs)
    if (!track.t_s.empty()) end_s = std::max(end_s, track.t_s.back());
  json j;
  j["scenario"] = run.scenario;
  j["run_dir"] = run.dir;
  j["sim_time_s"] = run.sim_time_s;
  j["network_settings"] = run.network;
  json ids = json::array();
  for (const auto& [id, track] : telemetry.mavs) ids.push_back(id);
  j["mavs"] = ids;
  j["events"] = events(run);
  json quantities = json::array();
  quantities.push_back(quantity(telemetry, "rel_alt_m", "altitude above home (m)", [](const MavTrack& m) -> const auto& {
    return m.rel_alt_m;
  }, end_s));
  quantities.push_back(quantity(telemetry, "speed_m_s", "speed (m/s)", [](const MavTrack& m) -> const auto& {
    return m.speed_m_s;
  }, end_s));
  for (const auto& name : telemetry.extra_columns) {
    quantities.push_back(quantity(telemetry, name, name, [&name](const MavTrack& m) -> const auto& { return m.extra.at(name); },
                                  end_s));
    quantities.back()["column"] = true;  // as telemetry.csv has it (its name may equal a derived one: speed_m_s)
  }
  j["quantities"] = quantities;
  j["paths"] = paths(telemetry);
  j["network"] = network(run);
  return j.dump();
}

}  // namespace skyweave::analysis
