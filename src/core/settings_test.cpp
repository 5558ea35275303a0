#include "skyweave/core/settings.hpp"

#include <gtest/gtest.h>

namespace skyweave {

TEST(Settings, TypedGettersAndErrorsNameFileLineField) {
  Settings s("network");
  s.set("range_m", "50", "a.yaml:7");
  s.set("latency_ms", "fast", "a.yaml:8");
  EXPECT_DOUBLE_EQ(s.get_double("range_m", 0), 50.0);
  EXPECT_DOUBLE_EQ(s.get_double("missing", 3.5), 3.5);
  try {
    (void)s.get_double("latency_ms", 1);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "a.yaml:8: field 'latency_ms' (network): expected a number, got 'fast'");
  }
}

TEST(Settings, RejectsUnusedKeysAndBadChoices) {
  Settings s;
  s.set("rnage_m", "5", "b.yaml:3");
  s.set("model", "foo", "b.yaml:2");
  KeyUse use;
  const Settings view = s.tracked_by(use);
  EXPECT_THROW(view.get_choice("model", "range", {"range", "wifi"}), ConfigError);
  try {
    view.reject_unused();
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "b.yaml:3: field 'rnage_m': unknown field (misspelt?)");
  }
  Settings t;
  t.set("ns3.attributes.X", "1", "c:1");
  KeyUse t_use;
  const Settings t_view = t.tracked_by(t_use);
  EXPECT_EQ(t_view.subtree("ns3.attributes").size(), 1u);
  EXPECT_NO_THROW(t_view.reject_unused());
}

// Reading leaves the values untouched: a second pass over the same settings (`skyweave validate`, then the run)
// starts from nothing read, so an unknown key is reported by both.
TEST(Settings, ReadsAreRecordedInTheTrackerNotTheSettings) {
  Settings s("vehicle 1 mission");
  s.set("altitude_m", "5", "d.yaml:4");
  s.set("altitud_m", "6", "d.yaml:5");
  const Settings before = s;
  for (int pass = 0; pass < 2; ++pass) {
    KeyUse use;
    const Settings view = s.tracked_by(use);
    EXPECT_DOUBLE_EQ(view.get_double("altitude_m", 0), 5.0);
    EXPECT_TRUE(use.used("altitude_m"));
    EXPECT_FALSE(use.used("altitud_m"));
    EXPECT_THROW(view.reject_unused(), ConfigError) << "pass " << pass;
  }
  (void)s.get_double("altitud_m", 0);  // reading the values themselves records nothing anywhere
  KeyUse fresh;
  EXPECT_THROW(s.tracked_by(fresh).reject_unused(), ConfigError);
  EXPECT_EQ(s.values().size(), before.values().size());
}

TEST(SettingsDeathTest, RejectUnusedNeedsATracker) {
  Settings s;
  s.set("x", "1", "e:1");
  EXPECT_DEATH(s.reject_unused(), "tracked_by");
}

}  // namespace skyweave
