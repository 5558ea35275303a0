// PID terms, integrator limit and anti-windup, filters and reset (ArduPilot AC_PID semantics).
#include "control/pid.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "control/bits_test_support.hpp"

namespace skyweave::autopilot {
namespace {

constexpr double kTwoPi = 6.283185307179586;

PidGains gains(double kp, double ki, double kd, double imax = 10.0) {
  PidGains g;
  g.kp = kp;
  g.ki = ki;
  g.kd = kd;
  g.imax = imax;
  return g;
}

TEST(Pid, ProportionalTermIsKpTimesError) {
  Pid pid(gains(2.0, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(pid.update(5.0, 2.0, 0.01), 6.0);
  EXPECT_DOUBLE_EQ(pid.update(2.0, 5.0, 0.01), -6.0);
}

TEST(Pid, FeedForwardScalesTheTargetNotTheError) {
  PidGains g;
  g.kff = 0.5;
  Pid pid(g);
  EXPECT_DOUBLE_EQ(pid.update(4.0, 4.0, 0.01), 2.0);
  EXPECT_DOUBLE_EQ(pid.update(4.0, 100.0, 0.01), 2.0);
}

TEST(Pid, IntegratorAccumulatesKiErrorDt) {
  Pid pid(gains(0.0, 2.0, 0.0));
  // 0.25 s steps are exact in binary: each step adds 1.5 * 2 * 0.25 = 0.75
  for (int i = 1; i <= 4; ++i) {
    const double out = pid.update(1.5, 0.0, 0.25);
    EXPECT_DOUBLE_EQ(pid.integrator(), 0.75 * i);
    EXPECT_DOUBLE_EQ(out, 0.75 * i);
  }
  // a negative error integrates back down
  pid.update(0.0, 1.5, 0.25);
  EXPECT_DOUBLE_EQ(pid.integrator(), 2.25);
}

TEST(Pid, IntegratorIsHeldWithinImaxBothWays) {
  Pid pid(gains(0.0, 1.0, 0.0, 0.5));
  for (int i = 0; i < 100; ++i) pid.update(10.0, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(pid.integrator(), 0.5);
  for (int i = 0; i < 100; ++i) pid.update(-10.0, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(pid.integrator(), -0.5);
  pid.set_integrator(7.0);
  EXPECT_DOUBLE_EQ(pid.integrator(), 0.5);
}

TEST(Pid, LimitFreezesWindUpButLetsTheIntegratorUnwind) {
  Pid pid(gains(0.0, 1.0, 0.0));
  pid.set_integrator(0.3);
  // saturated: an error that would grow the integrator further is ignored
  for (int i = 0; i < 10; ++i) pid.update(1.0, 0.0, 0.1, true);
  EXPECT_DOUBLE_EQ(pid.integrator(), 0.3);
  // an error towards zero still unwinds it
  pid.update(-1.0, 0.0, 0.1, true);
  EXPECT_NEAR(pid.integrator(), 0.2, 1e-12);
  // without the limit the same error grows it again
  pid.update(1.0, 0.0, 0.1, false);
  EXPECT_NEAR(pid.integrator(), 0.3, 1e-12);
}

TEST(Pid, ZeroKiClearsTheIntegrator) {
  Pid pid(gains(1.0, 0.0, 0.0));
  pid.set_integrator(0.4);
  EXPECT_DOUBLE_EQ(pid.update(1.0, 0.0, 0.1), 1.0);
  EXPECT_DOUBLE_EQ(pid.integrator(), 0.0);
}

TEST(Pid, DerivativeIsRateOfErrorChangeAndNoKickOnFirstStep) {
  Pid pid(gains(0.0, 0.0, 0.5));
  // the first step after construction only initialises the filters: no derivative kick
  EXPECT_DOUBLE_EQ(pid.update(3.0, 0.0, 0.25), 0.0);
  // error 3 -> 4 over 0.25 s: 4 /s, times kd
  EXPECT_DOUBLE_EQ(pid.update(4.0, 0.0, 0.25), 0.5 * 4.0);
  // error steady: derivative back to zero (unfiltered)
  EXPECT_DOUBLE_EQ(pid.update(4.0, 0.0, 0.25), 0.0);
}

TEST(Pid, DerivativeFilterIsFirstOrderLowPass) {
  const double dt = 0.01, cutoff_hz = 5.0;
  const double alpha = dt / (dt + 1.0 / (kTwoPi * cutoff_hz));
  PidGains g = gains(0.0, 0.0, 1.0);
  g.filt_d_hz = cutoff_hz;
  Pid pid(g);
  pid.update(0.0, 0.0, dt);
  const double raw_d = 1.0 / dt;  // error steps by 1 in one period
  const double first = pid.update(1.0, 0.0, dt);
  EXPECT_NEAR(first, alpha * raw_d, 1e-9);
  EXPECT_LT(first, raw_d);
  // error held: the filtered derivative decays geometrically by (1 - alpha)
  const double second = pid.update(1.0, 0.0, dt);
  EXPECT_NEAR(second, first * (1.0 - alpha), 1e-9);
}

TEST(Pid, ErrorFilterSmoothsSteps) {
  const double dt = 0.01, cutoff_hz = 2.0;
  const double alpha = dt / (dt + 1.0 / (kTwoPi * cutoff_hz));
  PidGains g = gains(1.0, 0.0, 0.0);
  g.filt_error_hz = cutoff_hz;
  Pid pid(g);
  // first step takes the raw error; later steps move towards it by alpha
  EXPECT_DOUBLE_EQ(pid.update(0.0, 0.0, dt), 0.0);
  EXPECT_NEAR(pid.update(1.0, 0.0, dt), alpha, 1e-12);
  double out = 0.0;
  for (int i = 0; i < 1000; ++i) out = pid.update(1.0, 0.0, dt);
  EXPECT_NEAR(out, 1.0, 1e-6);
}

TEST(Pid, ResetClearsIntegratorAndRestartsFilters) {
  PidGains g = gains(0.0, 1.0, 1.0);
  Pid pid(g);
  pid.update(1.0, 0.0, 0.1);
  pid.update(1.0, 0.0, 0.1);
  ASSERT_GT(pid.integrator(), 0.0);
  pid.reset();
  EXPECT_DOUBLE_EQ(pid.integrator(), 0.0);
  // a big error jump right after reset gives no derivative kick; only the new integral
  EXPECT_NEAR(pid.update(50.0, 0.0, 0.1), 5.0, 1e-12);
}

TEST(Pid, NonPositiveDtDoesNotIntegrate) {
  Pid pid(gains(1.0, 1.0, 1.0));
  EXPECT_DOUBLE_EQ(pid.update(2.0, 0.0, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(pid.integrator(), 0.0);
  EXPECT_TRUE(std::isfinite(pid.update(3.0, 0.0, -1.0)));
  EXPECT_DOUBLE_EQ(pid.integrator(), 0.0);
}

// The filter coefficients are kept between steps (issue 12): a new cut-off, written through gains() or
// set_gains(), or a new dt must be used from the next step on.
double lowpass_alpha(double cutoff_hz, double dt) { return dt / (dt + 1.0 / (kTwoPi * cutoff_hz)); }

TEST(Pid, NewDerivativeCutoffTakesEffectAtTheNextStep) {
  const double dt = 0.01;
  PidGains g = gains(0.0, 0.0, 1.0);
  g.filt_d_hz = 5.0;
  Pid pid(g);
  pid.update(0.0, 0.0, dt);
  const double first = pid.update(1.0, 0.0, dt);
  ASSERT_NEAR(first, lowpass_alpha(5.0, dt) / dt, 1e-9);
  pid.gains().filt_d_hz = 20.0;
  // error held: the derivative decays by (1 - alpha) of the new cut-off
  const double second = pid.update(1.0, 0.0, dt);
  EXPECT_NEAR(second, first * (1.0 - lowpass_alpha(20.0, dt)), 1e-9);
  g.filt_d_hz = 1.0;
  pid.set_gains(g);
  const double third = pid.update(1.0, 0.0, dt);
  EXPECT_NEAR(third, second * (1.0 - lowpass_alpha(1.0, dt)), 1e-9);
}

TEST(Pid, NewErrorCutoffAndNewDtTakeEffectAtTheNextStep) {
  PidGains g = gains(1.0, 0.0, 0.0);
  g.filt_error_hz = 2.0;
  Pid pid(g);
  EXPECT_DOUBLE_EQ(pid.update(0.0, 0.0, 0.01), 0.0);
  const double a1 = lowpass_alpha(2.0, 0.01);
  EXPECT_NEAR(pid.update(1.0, 0.0, 0.01), a1, 1e-12);
  g.filt_error_hz = 10.0;
  pid.set_gains(g);
  const double a2 = lowpass_alpha(10.0, 0.01);
  const double e2 = a1 + a2 * (1.0 - a1);
  EXPECT_NEAR(pid.update(1.0, 0.0, 0.01), e2, 1e-12);
  // same gains, longer period: the coefficient follows dt
  const double a3 = lowpass_alpha(10.0, 0.05);
  EXPECT_NEAR(pid.update(1.0, 0.0, 0.05), e2 + a3 * (1.0 - e2), 1e-12);
  // a non-positive dt restarts the filter at the raw error; the next step filters with the old dt's coefficient
  EXPECT_DOUBLE_EQ(pid.update(3.0, 0.0, 0.0), 3.0);
  EXPECT_NEAR(pid.update(1.0, 0.0, 0.05), 3.0 + a3 * (1.0 - 3.0), 1e-12);
}

TEST(Pid, NewGainsTakeEffectAfterAResetToo) {
  PidGains g = gains(0.0, 0.0, 1.0);
  g.filt_d_hz = 5.0;
  Pid pid(g);
  pid.update(0.0, 0.0, 0.01);
  pid.update(1.0, 0.0, 0.01);
  pid.reset();
  g.filt_d_hz = 0.0;  // unfiltered
  pid.set_gains(g);
  EXPECT_DOUBLE_EQ(pid.update(0.0, 0.0, 0.01), 0.0);
  EXPECT_NEAR(pid.update(1.0, 0.0, 0.01), 100.0, 1e-9);
}

using testing_bits::same_bits;

TEST(PidPair, EachLaneGivesTheBitsOfItsPid) {
  // filtered and unfiltered lanes, integrators that hit imax, saturation, resets, new gains (ki 0, negative, NaN),
  // a new dt, zero and negative dt: every output and integrator bit for bit as two Pids give them
  PidGains a{0.135, 0.135, 0.0036, 0.0, 0.5, 0.0, 20.0};
  PidGains b{0.18, 2.5, 0.0, 0.1, 0.05, 2.5, 0.0};
  Pid pa(a), pb(b);
  PidPair pair(a, b);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  double dt = 0.0025;
  for (int i = 0; i < 20000; ++i) {
    if (i % 997 == 0) {
      pa.reset();
      pb.reset();
      pair.reset();
    }
    if (i % 1499 == 700) {
      // each ki in turn after a positive one: 0 and negative clear the integrator, NaN leaves it
      const double kis[] = {0.2, 0.0, 0.3, -0.1, 0.2, std::numeric_limits<double>::quiet_NaN()};
      a.ki = kis[(i / 1499) % 6];
      b.ki = kis[(i / 1499 + 3) % 6];
      b.filt_d_hz = 10.0 + i % 7;
      pa.set_gains(a);
      pb.set_gains(b);
      pair.set_gains(a, b);
    }
    if (i % 2003 == 1000) dt = i % 3 == 0 ? 0.0 : (i % 3 == 1 ? -0.001 : 0.005);
    if (i % 2003 == 1003) dt = 0.0025;
    const double ta = u(rng), tb = u(rng), ma = u(rng), mb = u(rng);
    const bool limit = i % 5 == 0;
    const auto out = pair.update(ta, tb, ma, mb, dt, limit);
    EXPECT_TRUE(same_bits(out[0], pa.update(ta, ma, dt, limit))) << i;
    EXPECT_TRUE(same_bits(out[1], pb.update(tb, mb, dt, limit))) << i;
    EXPECT_TRUE(same_bits(pair.integrator(0), pa.integrator())) << i;
    EXPECT_TRUE(same_bits(pair.integrator(1), pb.integrator())) << i;
    if (::testing::Test::HasFailure()) break;
  }
}

}  // namespace
}  // namespace skyweave::autopilot
