#pragma once
// The flight controller's barometer: the International Standard Atmosphere's pressure at the vehicle's altitude
// (ICAO Doc 7488, troposphere: T = 288.15 K - 6.5 K/km h, p = 101325 Pa (T / 288.15 K)^5.25588) plus small
// Gaussian noise, like ArduPilot SITL's barometer (libraries/AP_HAL_SITL/sitl_barometer.cpp adds SIM_BARO_RND metres
// of noise to the altitude before converting it). The noise comes from a random stream the engine derives by name
// from the scenario seed, so runs repeat. It samples at a fixed rate whatever the telemetry rates.
#include <cstdint>

#include "skyweave/core/rng.hpp"
#include "skyweave/core/time.hpp"

namespace skyweave::autopilot {

/// ISA pressure (Pa) and temperature (deg C) at `alt_m` metres above mean sea level (troposphere, below 11 km).
double isa_pressure_pa(double alt_m);
double isa_temperature_c(double alt_m);

struct BarometerParams {
  /// Standard deviation of the altitude noise, metres (~1.2 Pa at sea level).
  double noise_m = 0.1;
  double sample_period_s = 0.1;  // 10 Hz, above every stream rate
};

class Barometer {
 public:
  explicit Barometer(uint64_t seed, const BarometerParams& params = {});
  /// Samples when a period has passed since the last sample (the first call always samples).
  void update(SimTime now, double alt_amsl_m) {
    // inline: the vehicle calls this every loop and it samples every 40th (400 Hz loop, 10 Hz sampling)
    if (!sampled_ || now >= next_sample_) sample(now, alt_amsl_m);
  }
  double pressure_pa() const { return pressure_pa_; }
  double temperature_c() const { return temperature_c_; }

 private:
  void sample(SimTime now, double alt_amsl_m);

  BarometerParams params_;
  Rng rng_;
  bool sampled_ = false;
  SimTime next_sample_;
  double pressure_pa_ = 101325.0;
  double temperature_c_ = 15.0;
};

}  // namespace skyweave::autopilot
