#include "power/barometer.hpp"

#include <cmath>

namespace skyweave::autopilot {
namespace {
constexpr double kSeaLevelPa = 101325.0;
constexpr double kSeaLevelK = 288.15;
constexpr double kLapseK_m = 0.0065;
constexpr double kExponent = 5.25588;  // g M / (R L)
}  // namespace

double isa_pressure_pa(double alt_m) { return kSeaLevelPa * std::pow(1.0 - kLapseK_m * alt_m / kSeaLevelK, kExponent); }
double isa_temperature_c(double alt_m) { return kSeaLevelK - kLapseK_m * alt_m - 273.15; }

Barometer::Barometer(uint64_t seed, const BarometerParams& params) : params_(params), rng_(seed) {}

void Barometer::sample(SimTime now, double alt_amsl_m) {
  sampled_ = true;
  next_sample_ = now + Duration::from_seconds(params_.sample_period_s);
  pressure_pa_ = isa_pressure_pa(alt_amsl_m + rng_.normal(0.0, params_.noise_m));
  temperature_c_ = isa_temperature_c(alt_amsl_m);
}

}  // namespace skyweave::autopilot
