#include "skyweave/net/registry.hpp"

#include <gtest/gtest.h>

namespace skyweave::net {
namespace {

TEST(NetworkRegistry, BuiltinsByName) {
  NetworkRegistry reg;
  register_builtin_network_models(reg);
  EXPECT_EQ(reg.names(), (std::vector<std::string>{"range", "wifi"}));
  RngStreams streams(1);
  for (const std::string name : {"range", "wifi"}) {
    Settings s("network");
    s.set("model", name, "a.yaml:2");
    auto m = reg.create(name, ModelContext{s, streams});
    ASSERT_TRUE(m);
    EXPECT_EQ(m->name(), name);
  }
}

TEST(NetworkRegistry, UnknownNameListsKnownOnes) {
  NetworkRegistry reg;
  register_builtin_network_models(reg);
  reg.add("custom", [](const ModelContext&) -> std::unique_ptr<NetworkModel> { return nullptr; });
  Settings s("network");
  s.set("model", "wfi", "a.yaml:2");
  RngStreams streams(1);
  try {
    (void)reg.create("wfi", ModelContext{s, streams});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "a.yaml:2: field 'model' (network): unknown network model 'wfi' (known: custom, range, wifi)");
  }
  Settings empty;
  EXPECT_THROW((void)reg.create("nope", ModelContext{empty, streams}), ConfigError);
}

TEST(NetworkRegistry, MisspeltKeysAreErrors) {
  NetworkRegistry reg;
  register_builtin_network_models(reg);
  RngStreams streams(1);
  Settings s("network");
  s.set("model", "range", "a.yaml:2");
  s.set("rnage_m", "50", "a.yaml:3");
  try {
    (void)reg.create("range", ModelContext{s, streams});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("a.yaml:3: field 'rnage_m'"), std::string::npos);
  }
  Settings w("network");
  w.set("model", "wifi", "b.yaml:2");
  w.set("rate", "11", "b.yaml:3");
  w.set("preamble_detecton", "false", "b.yaml:4");
  EXPECT_THROW((void)reg.create("wifi", ModelContext{w, streams}), ConfigError);
}

}  // namespace
}  // namespace skyweave::net
