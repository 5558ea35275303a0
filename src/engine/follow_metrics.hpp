#pragma once
// Formation-keeping figures for summary.json ("follow", scenario `follow:`): each follower's distance to its
// leader, sampled from the vehicles' true positions at the telemetry rate and kept for the steady-flight window
// (docs/scenario-format.md). The leader-follower mission (the UB-ANC paper's "Extensibility" experiment) is
// judged by them: every follower 10 m +- 2 m behind its leader.
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "skyweave/core/geo.hpp"
#include "skyweave/engine/scenario.hpp"

namespace skyweave::engine {

/// Summary of one pair's distances (metres); empty input gives samples == 0 and zeros.
struct DistanceStats {
  size_t samples = 0;
  double mean_m = 0, min_m = 0, p5_m = 0, p95_m = 0, max_m = 0;
  double p95_error_m = 0;  // 95th percentile of |distance - gap| (only with a gap)
};
/// Nearest-rank percentiles (the smallest sample with at least q of the samples at or below it).
DistanceStats distance_stats(std::vector<double> distances_m, std::optional<double> gap_m);

class FollowMetrics {
 public:
  explicit FollowMetrics(FollowMetricsConfig config) : config_(std::move(config)), samples_(config_.pairs.size()) {}
  /// One telemetry-rate sample; `position` gives a vehicle's true position (scenario NED).
  void sample(double t_s, const std::function<Vec3(MavId)>& position);
  /// The figures, with the steady window read from the steady MAV's event times (kind -> times).
  nlohmann::ordered_json summary(const std::map<std::string, std::vector<double>>& steady_mav_events) const;

 private:
  struct Sample {
    double t_s;
    double distance_m;
  };
  FollowMetricsConfig config_;
  std::vector<std::vector<Sample>> samples_;  // by pair
};

}  // namespace skyweave::engine
