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

void Pid::update_slow(double raw_error, double dt_s, bool limit) {
  if (reset_filter_ || dt_s <= 0.0) {
    reset_filter_ = false;
    error_ = raw_error;
    derivative_ = 0.0;
  } else {
    alpha_e_ = lowpass_alpha(gains_.filt_error_hz, dt_s);
    alpha_d_ = lowpass_alpha(gains_.filt_d_hz, dt_s);
    filter_dt_ = dt_s;  // (a NaN dt equals nothing, so it never takes the short path)
    filter(raw_error, dt_s);
  }
  if (dt_s > 0.0) {
    integrate(dt_s, limit);
  } else if (gains_.ki <= 0.0) {
    integrator_ = 0.0;
  }
}

void PidPair::set_gains(const PidGains& a, const PidGains& b) {
  gains_[0] = a;
  gains_[1] = b;
  kp_ = V2{a.kp, b.kp};
  ki_ = V2{a.ki, b.ki};
  kd_ = V2{a.kd, b.kd};
  kff_ = V2{a.kff, b.kff};
  imax_ = V2{a.imax, b.imax};
  filter_dt_ = kNoDt;
}

// Pid::update_slow, lane by lane
void PidPair::update_slow(V2 raw_error, double dt_s, bool limit) {
  if (reset_filter_ || dt_s <= 0.0) {
    reset_filter_ = false;
    error_ = raw_error;
    derivative_ = V2{0.0, 0.0};
  } else {
    alpha_e_ = V2{lowpass_alpha(gains_[0].filt_error_hz, dt_s), lowpass_alpha(gains_[1].filt_error_hz, dt_s)};
    alpha_d_ = V2{lowpass_alpha(gains_[0].filt_d_hz, dt_s), lowpass_alpha(gains_[1].filt_d_hz, dt_s)};
    filter_dt_ = dt_s;
    filter(raw_error, dt_s);
  }
  if (dt_s > 0.0) {
    integrate(dt_s, limit);
  } else {
    const V2 zero{0.0, 0.0};
    integrator_ = ki_ <= zero ? zero : integrator_;
  }
}

}  // namespace skyweave::autopilot
