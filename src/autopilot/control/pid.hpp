#pragma once
// PID with feed-forward, integrator limit and first-order filters on error and derivative, after ArduPilot's
// AC_PID. Time is passed in (dt_s); no clock. The integrator freezes while the caller reports saturation.
#include <cmath>

namespace skyweave::autopilot {

struct PidGains {
  double kp = 0.0;
  double ki = 0.0;
  double kd = 0.0;
  double kff = 0.0;
  double imax = 0.0;           // integrator limit (absolute, output units)
  double filt_error_hz = 0.0;  // 0 = unfiltered
  double filt_d_hz = 0.0;      // 0 = unfiltered
};

class Pid {
 public:
  Pid() = default;
  explicit Pid(const PidGains& gains) : gains_(gains) {}

  /// One controller step: returns P + I + D + FF. With `limit` set the integrator only moves towards zero.
  double update(double target, double measurement, double dt_s, bool limit = false);
  void reset() { integrator_ = 0.0; reset_filter_ = true; }
  /// Limits to +-imax; a NaN becomes +imax (the result std::fmax(-imax, std::fmin(imax, i)) gives), written as
  /// compares so the per-step path makes no libm calls.
  void set_integrator(double i) {
    const double upper = i < gains_.imax ? i : gains_.imax;
    integrator_ = upper > -gains_.imax ? upper : -gains_.imax;
  }
  double integrator() const { return integrator_; }
  PidGains& gains() { return gains_; }
  const PidGains& gains() const { return gains_; }

 private:
  PidGains gains_;
  double error_ = 0.0;
  double derivative_ = 0.0;
  double integrator_ = 0.0;
  bool reset_filter_ = true;
  // filter coefficients cached for the last (dt, cut-off) seen: the loop rate is fixed
  double alpha_dt_ = -1.0, alpha_e_hz_ = -1.0, alpha_d_hz_ = -1.0;
  double alpha_e_ = 1.0, alpha_d_ = 1.0;
};

}  // namespace skyweave::autopilot
