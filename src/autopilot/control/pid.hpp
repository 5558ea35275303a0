#pragma once
// PID with feed-forward, integrator limit and first-order filters on error and derivative, after ArduPilot's
// AC_PID. Time is passed in (dt_s); no clock. The integrator freezes while the caller reports saturation.
#include <array>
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

/// The error's and its derivative's first-order filters, for a double or a vector of lanes (PidPair).
template <class T>
inline void low_pass_error_and_derivative(T& error, T& derivative, T raw_error, T alpha_e, T alpha_d, double dt_s) {
  const T prev = error;
  error += alpha_e * (raw_error - error);
  const T d = (error - prev) / dt_s;
  derivative += alpha_d * (d - derivative);
}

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
  /// reset() (or construction) since the last update(): the next update() starts the filters from its own error and
  /// the integrator from 0, whatever came before.
  bool reset_pending() const { return reset_filter_; }
  /// For changing the gains: write through the reference before the next update() (the filter coefficients are
  /// worked out again then); set_gains() is the safe form.
  PidGains& gains() { filter_dt_ = kNoDt; return gains_; }
  const PidGains& gains() const { return gains_; }
  void set_gains(const PidGains& g) { gains() = g; }

 private:
  static constexpr double kNoDt = std::numeric_limits<double>::quiet_NaN();  // equals no dt

  void filter(double raw_error, double dt_s) {
    low_pass_error_and_derivative(error_, derivative_, raw_error, alpha_e_, alpha_d_, dt_s);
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

/// Two PIDs stepped together, for loops that share dt, the saturation flag and resets (the roll and pitch rate
/// loops): each lane computes exactly what a Pid with its gains does, with the same operations in the same order, and
/// the two lanes go through one SSE2 instruction each (GCC vector extensions; issue 12: half the rate PIDs' cost).
class PidPair {
 public:
  PidPair(const PidGains& a, const PidGains& b) { set_gains(a, b); }

  /// Both lanes' Pid::update(target[i], measurement[i], dt_s, limit); returns {out_a, out_b}.
  std::array<double, 2> update(double target_a, double target_b, double measurement_a, double measurement_b,
                               double dt_s, bool limit) {
    const V2 target{target_a, target_b};
    const V2 raw_error = target - V2{measurement_a, measurement_b};
    if (dt_s == filter_dt_) {
      filter(raw_error, dt_s);
      integrate(dt_s, limit);
    } else {
      update_slow(raw_error, dt_s, limit);
    }
    const V2 out = kp_ * error_ + integrator_ + kd_ * derivative_ + kff_ * target;
    return {out[0], out[1]};
  }
  void reset() { integrator_ = V2{0.0, 0.0}; reset_filter_ = true; filter_dt_ = kNoDt; }
  bool reset_pending() const { return reset_filter_; }
  double integrator(int lane) const { return integrator_[lane]; }
  const PidGains& gains(int lane) const { return gains_[lane]; }
  /// Replaces both lanes' gains (the integrators are kept); the filter coefficients are worked out at the next step.
  void set_gains(const PidGains& a, const PidGains& b);

 private:
  using V2 = double __attribute__((vector_size(16)));
  using M2 = long __attribute__((vector_size(16)));  // a V2 comparison's lanes: -1 true, 0 false
  static constexpr double kNoDt = std::numeric_limits<double>::quiet_NaN();

  void filter(V2 raw_error, double dt_s) {
    low_pass_error_and_derivative(error_, derivative_, raw_error, alpha_e_, alpha_d_, dt_s);
  }
  // Pid::integrate with its branches as lane masks: ki > 0 moves the integrator (while `limit` only towards zero),
  // ki <= 0 clears it, a NaN ki leaves it
  void integrate(double dt_s, bool limit) {
    const V2 zero{0.0, 0.0};
    const V2 delta = error_ * ki_ * dt_s;
    const M2 moves = limit ? M2((delta > zero) != (integrator_ > zero)) : M2{-1, -1};
    const V2 sum = integrator_ + delta;
    const V2 upper = sum < imax_ ? sum : imax_;  // Pid::set_integrator
    const V2 limited = upper > -imax_ ? upper : -imax_;
    const V2 kept = ki_ <= zero ? zero : integrator_;
    integrator_ = ((ki_ > zero) & moves) ? limited : kept;
  }
  void update_slow(V2 raw_error, double dt_s, bool limit);

  PidGains gains_[2];
  V2 kp_{}, ki_{}, kd_{}, kff_{}, imax_{};
  V2 error_{}, derivative_{}, integrator_{};
  V2 alpha_e_{1.0, 1.0}, alpha_d_{1.0, 1.0};
  bool reset_filter_ = true;
  double filter_dt_ = kNoDt;  // as Pid's
};

}  // namespace skyweave::autopilot
