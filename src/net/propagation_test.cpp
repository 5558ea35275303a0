#include "skyweave/net/propagation.hpp"

#include <gtest/gtest.h>

namespace skyweave::net {
namespace {

TEST(Propagation, LogDistanceDefaultsMatchNs3) {
  PropagationConfig c;  // exponent 3, 46.6777 dB at 1 m
  EXPECT_DOUBLE_EQ(path_loss_db(c, 0.0), 46.6777);
  EXPECT_DOUBLE_EQ(path_loss_db(c, 1.0), 46.6777);
  EXPECT_NEAR(path_loss_db(c, 10.0), 76.6777, 1e-9);
  EXPECT_NEAR(path_loss_db(c, 100.0), 106.6777, 1e-9);
  // ns-3.37 defaults (WifiPhy TxPowerStart 16.0206 dBm, ThresholdPreambleDetectionModel MinimumRssi -82 dBm):
  // with the default log-distance loss the preamble gate sits at ~51.5 m
  EXPECT_NEAR(16.0206 - path_loss_db(c, 51.5), -82.0, 0.05);
  c.exponent = 2.0;
  c.reference_loss_db = 40.0;
  EXPECT_NEAR(path_loss_db(c, 10.0), 60.0, 1e-9);
}

TEST(Propagation, FriisMatchesNs3Defaults) {
  PropagationConfig c;
  c.kind = PropagationKind::Friis;
  // 5.15 GHz at 1 m: 46.684 dB with c = 299792458 m/s (ns-3's 46.6777 log-distance default assumed c = 3e8)
  EXPECT_NEAR(path_loss_db(c, 1.0), 46.6839, 1e-3);
  c.frequency_hz = 2.412e9;
  EXPECT_NEAR(path_loss_db(c, 1.0), 40.095, 1e-3);
  c.frequency_hz = 2.437e9;
  EXPECT_NEAR(path_loss_db(c, 1.0), 40.185, 1e-3);
  EXPECT_NEAR(path_loss_db(c, 100.0) - path_loss_db(c, 10.0), 20.0, 1e-9);  // 1/d^2
  EXPECT_EQ(path_loss_db(c, 0.0), 0.0);
  c.min_loss_db = 50.0;
  EXPECT_EQ(path_loss_db(c, 1.0), 50.0);
}

TEST(Propagation, UnitsAndNoise) {
  EXPECT_NEAR(dbm_to_w(16.0206), 0.040, 1e-6);  // 40 mW
  EXPECT_NEAR(w_to_dbm(1e-3), 0.0, 1e-12);
  EXPECT_NEAR(ratio_to_db(db_to_ratio(7.0)), 7.0, 1e-12);
  // thermal noise kTB (ns-3 InterferenceHelper, T = 290 K) + NF 7 dB: -93.97 dBm over 20 MHz, -93.55 over 22 MHz
  EXPECT_NEAR(w_to_dbm(noise_floor_w(20e6, 7.0)), -93.97, 0.005);
  EXPECT_NEAR(w_to_dbm(noise_floor_w(22e6, 7.0)), -93.55, 0.005);
  EXPECT_EQ(propagation_delay(299.792458).count_ns(), 1000);
  EXPECT_EQ(propagation_delay(0.0).count_ns(), 0);
}

}  // namespace
}  // namespace skyweave::net
