// ParamSpecs: declared parameters read through Settings' getters (same messages), defaults, integer ranges,
// undeclared keys, and the texts `skyweave list` prints.
#include "skyweave/agent/mission_params.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "skyweave/agent/agent.hpp"

namespace skyweave::agent {
namespace {

const ParamSpecs& specs() {
  static const ParamSpecs s{
      ParamSpec::number("altitude_m", 5.0, "height", "m").in(1.0, 200.0),
      ParamSpec::integer("stops", 20, "stops").in(1, 255),
      ParamSpec::integer("count", 3, "count").at_least(1),
      ParamSpec::integer("bytes", 7, "size", "bytes").in(6, 100, "header is 6 bytes"),
      ParamSpec::flag("wait", false, "wait first"),
      ParamSpec::text("message", "hello", "text"),
      ParamSpec::choice("direction", "cw", {"cw", "ccw"}, "direction"),
  };
  return s;
}

Settings given(std::initializer_list<std::pair<std::string, std::string>> kv) {
  Settings s("vehicle 1 mission");
  int line = 1;
  for (const auto& [k, v] : kv) s.set(k, v, "m.yaml:" + std::to_string(line++));
  return s;
}

std::string error_of(const Settings& s) {
  try {
    specs().read(s);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(MissionParams, DefaultsWhenNotGiven) {
  const ParamValues v = specs().read(given({}));
  EXPECT_DOUBLE_EQ(v.number("altitude_m"), 5.0);
  EXPECT_EQ(v.integer("stops"), 20);
  EXPECT_FALSE(v.flag("wait"));
  EXPECT_EQ(v.text("message"), "hello");
  EXPECT_EQ(v.text("direction"), "cw");
}

TEST(MissionParams, GivenValuesAreRead) {
  const ParamValues v = specs().read(given({{"altitude_m", "12.5"}, {"wait", "true"}, {"direction", "ccw"}, {"stops", "7"}}));
  EXPECT_DOUBLE_EQ(v.number("altitude_m"), 12.5);
  EXPECT_TRUE(v.flag("wait"));
  EXPECT_EQ(v.text("direction"), "ccw");
  EXPECT_EQ(v.integer("stops"), 7);
}

TEST(MissionParams, ErrorsAreTheGettersOwn) {
  const Settings bad = given({{"altitude_m", "500"}});
  std::string getter;
  try {
    bad.get_double_in("altitude_m", 5.0, 1.0, 200.0);
  } catch (const ConfigError& e) {
    getter = e.what();
  }
  ASSERT_FALSE(getter.empty());
  EXPECT_EQ(error_of(bad), getter);
}

TEST(MissionParams, IntegerRangesNameTheBounds) {
  EXPECT_EQ(error_of(given({{"stops", "0"}})), "m.yaml:1: field 'stops' (vehicle 1 mission): must be 1..255");
  EXPECT_EQ(error_of(given({{"count", "0"}})), "m.yaml:1: field 'count' (vehicle 1 mission): must be at least 1");
  EXPECT_EQ(error_of(given({{"bytes", "5"}})),
            "m.yaml:1: field 'bytes' (vehicle 1 mission): must be 6..100 (header is 6 bytes)");
}

TEST(MissionParams, UndeclaredKeyNamesTheDeclaredOnes) {
  try {
    specs().reject_undeclared(given({{"altitude_m", "5"}, {"stosp", "3"}}));
    FAIL() << "an undeclared key passed";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "m.yaml:2: field 'stosp' (vehicle 1 mission): unknown field (did you mean stops?); expected "
                           "one of: altitude_m, stops, count, bytes, wait, message, direction");
  }
  EXPECT_NO_THROW(specs().reject_undeclared(given({{"stops", "3"}})));
}

TEST(MissionParams, UndeclaredOrMistypedAccessIsAProgrammingError) {
  const ParamValues v = specs().read(given({}));
  EXPECT_THROW(v.number("nope"), std::logic_error);
  EXPECT_THROW(v.number("stops"), std::logic_error);
}

TEST(MissionParams, ListTexts) {
  const auto& s = specs().specs();
  EXPECT_EQ(s[0].type_name(), "number");
  EXPECT_EQ(s[0].default_text(), "5");
  EXPECT_EQ(s[0].range_text(), "1..200");
  EXPECT_EQ(s[2].range_text(), ">= 1");
  EXPECT_EQ(s[4].default_text(), "false");
  EXPECT_EQ(s[5].range_text(), "");
  EXPECT_EQ(s[6].range_text(), "cw, ccw");
  EXPECT_EQ(ParamSpec::required_text("file", "plan").default_text(), "(required)");
}

TEST(MissionParams, RegistryRejectsUndeclaredKeysAfterTheFactory) {
  MissionRegistry r;
  r.add("m", "declared", specs(), [](const MissionSetup& s) {
    specs().read(s.params);
    return std::make_unique<Agent>();
  });
  r.add("free", "undeclared", [](const MissionSetup&) { return std::make_unique<Agent>(); });
  const Settings p = given({{"stosp", "1"}});
  EXPECT_THROW(r.create("m", MissionSetup{p, "", 1}), ConfigError);
  EXPECT_NO_THROW(r.create("free", MissionSetup{p, "", 1}));  // the engine's reject_unused catches it there
  ASSERT_NE(r.params("m"), nullptr);
  EXPECT_EQ(r.params("m")->specs().size(), 7u);
  EXPECT_EQ(r.params("free"), nullptr);
}

}  // namespace
}  // namespace skyweave::agent
