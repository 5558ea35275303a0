#pragma once
// PID with feed-forward, integrator limit and first-order filters on error and derivative, after ArduPilot's
// AC_PID. Time is passed in (dt_s); no clock. The integrator freezes while the caller reports saturation.
#include <cmath>
#include <limits>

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
  /// Inline, with one compare on the usual path (issue 12): the filter coefficients depend only on dt and the
  /// cut-offs, which change on PARAM_SET, so they are kept for `filter_dt_` until gains() or reset() clears it.
  double update(double target, double measurement, double dt_s, bool limit = false) {
    const double raw_error = target - measurement;
    if (dt_s == filter_dt_) {
      filter(raw_error, dt_s);
      integrate(dt_s, limit);
    } else {
      update_slow(raw_error, dt_s, limit);
    }
    return gains_.kp * error_ + integrator_ + gains_.kd * derivative_ + gains_.kff * target;
  }
  void reset() { integrator_ = 0.0; reset_filter_ = true; filter_dt_ = kNoDt; }
  /// Limits to +-imax; a NaN becomes +imax (the result std::fmax(-imax, std::fmin(imax, i)) gives), written as
  /// compares so the per-step path makes no libm calls.
  void set_integrator(double i) {
    const double upper = i < gains_.imax ? i : gains_.imax;
    integrator_ = upper > -gains_.imax ? upper : -gains_.imax;
  }
  double integrator() const { return integrator_; }
  /// For changing the gains: write through the reference before the next update() (the filter coefficients are
  /// worked out again then); set_gains() is the safe form.
  PidGains& gains() { filter_dt_ = kNoDt; return gains_; }
  const PidGains& gains() const { return gains_; }
  void set_gains(const PidGains& g) { gains() = g; }

 private:
  static constexpr double kNoDt = std::numeric_limits<double>::quiet_NaN();  // equals no dt

  void filter(double raw_error, double dt_s) {
    const double prev = error_;
    error_ += alpha_e_ * (raw_error - error_);
    const double d = (error_ - prev) / dt_s;
    derivative_ += alpha_d_ * (d - derivative_);
  }
  /// dt_s > 0.
  void integrate(double dt_s, bool limit) {
    if (gains_.ki > 0.0) {
      const double delta = error_ * gains_.ki * dt_s;
      // while saturated only let the integrator unwind
      if (!limit || (delta > 0.0) != (integrator_ > 0.0)) set_integrator(integrator_ + delta);
    } else if (gains_.ki <= 0.0) {
      integrator_ = 0.0;
    }
  }
  /// First step after a reset, a non-positive dt, or a new dt or gains: works out the filter coefficients.
  void update_slow(double raw_error, double dt_s, bool limit);

  PidGains gains_;
  double error_ = 0.0;
  double derivative_ = 0.0;
  double integrator_ = 0.0;
  bool reset_filter_ = true;
  // dt the filter coefficients alpha_e_/alpha_d_ hold for; kNoDt while a reset is pending or after gains()
  double filter_dt_ = kNoDt;
  double alpha_e_ = 1.0, alpha_d_ = 1.0;
};

}  // namespace skyweave::autopilot
