#include "skyweave/net/propagation.hpp"

#include <algorithm>
#include <cmath>

namespace skyweave::net {

double path_loss_db(const PropagationConfig& c, double distance_m) {
  switch (c.kind) {
    case PropagationKind::LogDistance:
      if (distance_m <= c.reference_distance_m) return c.reference_loss_db;
      return c.reference_loss_db + 10.0 * c.exponent * std::log10(distance_m / c.reference_distance_m);
    case PropagationKind::Friis: {
      // ns-3 FriisPropagationLossModel: no loss at d <= 0, never less than min_loss_db
      if (distance_m <= 0.0) return c.min_loss_db;
      const double lambda_m = kSpeedOfLight_m_s / c.frequency_hz;
      const double loss_db = -10.0 * std::log10((lambda_m * lambda_m) / (16.0 * M_PI * M_PI * distance_m * distance_m * c.system_loss));
      return std::max(loss_db, c.min_loss_db);
    }
  }
  return 0.0;
}

std::string to_string(PropagationKind kind) { return kind == PropagationKind::Friis ? "friis" : "log-distance"; }

// same conversions as ns-3 (wifi-utils.cc) so threshold comparisons round the same way
double dbm_to_w(double dbm) { return std::pow(10.0, dbm / 10.0) / 1000.0; }
double w_to_dbm(double w) { return 10.0 * std::log10(w) + 30.0; }
double db_to_ratio(double db) { return std::pow(10.0, db / 10.0); }
double ratio_to_db(double ratio) { return 10.0 * std::log10(ratio); }

double noise_floor_w(double bandwidth_hz, double noise_figure_db) {
  return db_to_ratio(noise_figure_db) * kBoltzmann_j_k * kNoiseTemperature_k * bandwidth_hz;
}

Duration propagation_delay(double distance_m) {
  return Duration::ns(static_cast<int64_t>(std::llround(distance_m / kSpeedOfLight_m_s * 1e9)));
}

}  // namespace skyweave::net
