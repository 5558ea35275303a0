#pragma once
// Link budget helpers calibrated to ns-3.37 defaults: LogDistance (exponent 3, 46.6777 dB at 1 m) and Friis
// (5.15 GHz), dBm/W conversions, thermal noise floor and speed-of-light propagation delay.
#include <string>

#include "skyweave/core/time.hpp"

namespace skyweave::net {

inline constexpr double kSpeedOfLight_m_s = 299792458.0;
inline constexpr double kBoltzmann_j_k = 1.3803e-23;  // ns-3's value (not CODATA), so noise floors match
inline constexpr double kNoiseTemperature_k = 290.0;

enum class PropagationKind { LogDistance, Friis };

struct PropagationConfig {
  PropagationKind kind = PropagationKind::LogDistance;
  // log-distance: L(d) = L0 + 10 n log10(d/d0), L0 for d <= d0
  double exponent = 3.0;
  double reference_distance_m = 1.0;
  double reference_loss_db = 46.6777;
  // friis: L(d) = -10 log10(lambda^2 / (16 pi^2 d^2 system_loss)), at least min_loss_db
  double frequency_hz = 5.15e9;
  double system_loss = 1.0;
  double min_loss_db = 0.0;
};

/// Path loss in dB at 3-D distance `distance_m` (>= 0).
double path_loss_db(const PropagationConfig& config, double distance_m);

/// "log-distance" or "friis".
std::string to_string(PropagationKind kind);

double dbm_to_w(double dbm);
double w_to_dbm(double w);
double db_to_ratio(double db);
double ratio_to_db(double ratio);

/// Receiver noise floor k T B F in watts (B in Hz, F the noise figure in dB).
double noise_floor_w(double bandwidth_hz, double noise_figure_db);

/// Speed-of-light delay, rounded to the nearest nanosecond.
Duration propagation_delay(double distance_m);

}  // namespace skyweave::net
