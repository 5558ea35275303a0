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
  EXPECT_THROW(s.get_choice("model", "range", {"range", "wifi"}), ConfigError);
  EXPECT_THROW(s.reject_unused(), ConfigError);
  Settings t;
  t.set("ns3.attributes.X", "1", "c:1");
  EXPECT_EQ(t.subtree("ns3.attributes").size(), 1u);
  EXPECT_NO_THROW(t.reject_unused());
}

}  // namespace skyweave
