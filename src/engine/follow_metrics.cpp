#include "follow_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace skyweave::engine {
namespace {

double nearest_rank(const std::vector<double>& sorted, double q) {
  const size_t rank = static_cast<size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::clamp<size_t>(rank, 1, sorted.size()) - 1];
}

std::optional<double> first(const std::map<std::string, std::vector<double>>& events, const std::string& kind) {
  const auto it = events.find(kind);
  if (it == events.end() || it->second.empty()) return std::nullopt;
  return it->second.front();
}

}  // namespace

DistanceStats distance_stats(std::vector<double> d, std::optional<double> gap_m) {
  DistanceStats s;
  s.samples = d.size();
  if (d.empty()) return s;
  std::sort(d.begin(), d.end());
  double sum = 0;
  for (double v : d) sum += v;
  s.mean_m = sum / static_cast<double>(d.size());
  s.min_m = d.front();
  s.max_m = d.back();
  s.p5_m = nearest_rank(d, 0.05);
  s.p95_m = nearest_rank(d, 0.95);
  if (gap_m) {
    std::vector<double> err;
    err.reserve(d.size());
    for (double v : d) err.push_back(std::abs(v - *gap_m));
    std::sort(err.begin(), err.end());
    s.p95_error_m = nearest_rank(err, 0.95);
  }
  return s;
}

void FollowMetrics::sample(double t_s, const std::function<Vec3(MavId)>& position) {
  for (size_t i = 0; i < config_.pairs.size(); ++i) {
    const auto& p = config_.pairs[i];
    samples_[i].push_back({t_s, (position(p.follower) - position(p.leader)).norm()});
  }
}

nlohmann::ordered_json FollowMetrics::summary(const std::map<std::string, std::vector<double>>& events) const {
  nlohmann::ordered_json j;
  const auto from = first(events, config_.from_event);
  const auto to = first(events, config_.to_event);
  nlohmann::ordered_json window;
  window["mav"] = config_.steady_mav;
  window["from_event"] = config_.from_event;
  window["to_event"] = config_.to_event;
  window["settle_s"] = config_.settle_s;
  // no window when either event never happened (the run ended early): every pair then has 0 samples
  const bool have = from && to;
  window["start_s"] = have ? nlohmann::ordered_json(*from + config_.settle_s) : nlohmann::ordered_json();
  window["end_s"] = have ? nlohmann::ordered_json(*to) : nlohmann::ordered_json();
  j["steady"] = window;
  if (config_.gap_m) j["gap_m"] = *config_.gap_m;
  nlohmann::ordered_json pairs = nlohmann::ordered_json::array();
  for (size_t i = 0; i < config_.pairs.size(); ++i) {
    std::vector<double> d;
    if (have)
      for (const Sample& s : samples_[i])
        if (s.t_s >= *from + config_.settle_s && s.t_s <= *to) d.push_back(s.distance_m);
    const DistanceStats st = distance_stats(std::move(d), config_.gap_m);
    nlohmann::ordered_json pj;
    pj["follower"] = config_.pairs[i].follower;
    pj["leader"] = config_.pairs[i].leader;
    pj["samples"] = st.samples;
    pj["mean_m"] = st.mean_m;
    pj["min_m"] = st.min_m;
    pj["p5_m"] = st.p5_m;
    pj["p95_m"] = st.p95_m;
    pj["max_m"] = st.max_m;
    if (config_.gap_m) pj["p95_error_m"] = st.p95_error_m;
    pairs.push_back(pj);
  }
  j["pairs"] = pairs;
  return j;
}

}  // namespace skyweave::engine
