#include "control/pid.hpp"

namespace skyweave::autopilot {
namespace {

constexpr double kTwoPi = 6.283185307179586;

double lowpass_alpha(double cutoff_hz, double dt_s) {
  if (cutoff_hz <= 0.0) return 1.0;
  const double rc = 1.0 / (kTwoPi * cutoff_hz);
  return dt_s / (dt_s + rc);
}

}  // namespace

double Pid::update(double target, double measurement, double dt_s, bool limit) {
  const double raw_error = target - measurement;
  if (reset_filter_ || dt_s <= 0.0) {
    reset_filter_ = false;
    error_ = raw_error;
    derivative_ = 0.0;
  } else {
    if (dt_s != alpha_dt_ || gains_.filt_error_hz != alpha_e_hz_ || gains_.filt_d_hz != alpha_d_hz_) {
      alpha_dt_ = dt_s;
      alpha_e_hz_ = gains_.filt_error_hz;
      alpha_d_hz_ = gains_.filt_d_hz;
      alpha_e_ = lowpass_alpha(gains_.filt_error_hz, dt_s);
      alpha_d_ = lowpass_alpha(gains_.filt_d_hz, dt_s);
    }
    const double prev = error_;
    error_ += alpha_e_ * (raw_error - error_);
    const double d = (error_ - prev) / dt_s;
    derivative_ += alpha_d_ * (d - derivative_);
  }
  if (gains_.ki > 0.0 && dt_s > 0.0) {
    const double delta = error_ * gains_.ki * dt_s;
    // while saturated only let the integrator unwind
    if (!limit || (delta > 0.0) != (integrator_ > 0.0)) {
      set_integrator(integrator_ + delta);
    }
  } else if (gains_.ki <= 0.0) {
    integrator_ = 0.0;
  }
  return gains_.kp * error_ + integrator_ + gains_.kd * derivative_ + gains_.kff * target;
}

}  // namespace skyweave::autopilot
