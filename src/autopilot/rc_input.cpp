#include "rc_input.hpp"

#include <algorithm>
#include <cmath>

#include "vehicle.hpp"

namespace skyweave::autopilot {
namespace {

double stick(double pwm, double lo, double trim, double hi) {
  if (pwm >= trim) return hi > trim ? std::clamp((pwm - trim) / (hi - trim), 0.0, 1.0) : 0.0;
  return trim > lo ? std::clamp((pwm - trim) / (trim - lo), -1.0, 0.0) : 0.0;
}

}  // namespace

RcInput::RcInput(Vehicle& vehicle, MessageRouter& router) : vehicle_(vehicle), pilot_valid_(&vehicle.pilot().valid) {
  router.on_addressed<mavlink::RcChannelsOverride>(
      [this](Channel&, const mavlink::Frame&, const mavlink::RcChannelsOverride& m) { rc_override(m); });
  // MANUAL_CONTROL names only a target system, and must name ours
  router.on<mavlink::ManualControl>([this](Channel&, const mavlink::Frame&, const mavlink::ManualControl& m) {
    if (m.target == vehicle_.sysid()) manual_control(m);
  });
}

void RcInput::rc_override(const mavlink::RcChannelsOverride& m) {
  const Params& p = vehicle_.params();
  using P = ParamId;
  const uint16_t raw[8] = {m.chan1_raw, m.chan2_raw, m.chan3_raw, m.chan4_raw,
                           m.chan5_raw, m.chan6_raw, m.chan7_raw, m.chan8_raw};
  auto channel_pwm = [&](int map) -> double {
    if (map < 1 || map > 8) return 0.0;
    const uint16_t v = raw[map - 1];
    return (v == 0 || v == 65535) ? 0.0 : static_cast<double>(v);  // 0 releases, UINT16_MAX ignores
  };
  PilotInput& in = vehicle_.pilot();
  const double r = channel_pwm(p.get_int(P::RCMAP_ROLL));
  const double pi = channel_pwm(p.get_int(P::RCMAP_PITCH));
  const double t = channel_pwm(p.get_int(P::RCMAP_THROTTLE));
  const double y = channel_pwm(p.get_int(P::RCMAP_YAW));
  if (r == 0.0 && pi == 0.0 && t == 0.0 && y == 0.0) {
    in.valid = false;
    return;
  }
  if (r > 0.0) in.roll = stick(r, p.get(P::RC1_MIN), p.get(P::RC1_TRIM), p.get(P::RC1_MAX));
  if (pi > 0.0) in.pitch = stick(pi, p.get(P::RC2_MIN), p.get(P::RC2_TRIM), p.get(P::RC2_MAX));
  if (t > 0.0) in.throttle = std::clamp((t - p.get(P::RC3_MIN)) / (p.get(P::RC3_MAX) - p.get(P::RC3_MIN)), 0.0, 1.0);
  if (y > 0.0) in.yaw = stick(y, p.get(P::RC4_MIN), p.get(P::RC4_TRIM), p.get(P::RC4_MAX));
  in.valid = true;
  in.updated = vehicle_.now();
}

void RcInput::manual_control(const mavlink::ManualControl& m) {
  PilotInput& in = vehicle_.pilot();
  // x forward (nose down), y right, z throttle 0..1000, r yaw right; INT16_MAX marks an unused axis
  auto axis = [](int16_t v) { return v == INT16_MAX ? 0.0 : std::clamp(v / 1000.0, -1.0, 1.0); };
  in.pitch = -axis(m.x);
  in.roll = axis(m.y);
  in.throttle = m.z == INT16_MAX ? 0.0 : std::clamp(m.z / 1000.0, 0.0, 1.0);
  in.yaw = axis(m.r);
  in.valid = true;
  in.updated = vehicle_.now();
}

void RcInput::expire_stale() {
  PilotInput& in = vehicle_.pilot();
  const double timeout_s = vehicle_.params().get(ParamId::RC_OVERRIDE_TIME);
  if (timeout_s > 0.0 && vehicle_.now() - in.updated > Duration::from_seconds(timeout_s)) {
    in = PilotInput{};
  }
}

}  // namespace skyweave::autopilot
