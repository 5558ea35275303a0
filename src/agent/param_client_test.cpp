// ParamClient against a scripted autopilot: only MAVLink frames cross the transport.
#include "skyweave/agent/param_client.hpp"

#include <gtest/gtest.h>

#include "protocol_test_support.hpp"
#include "skyweave/mavlink/enums.hpp"

namespace skyweave::agent {
namespace {

using mavlink::MavParamType;
using mavlink::to_wire;
using test::from_autopilot;
using test::of_type;

constexpr uint16_t kNoIndex = 65535;  // PARAM_VALUE.param_index of a set echo (ArduPilot): index not given

const char* kNames[10] = {"SYSID_THISMAV", "WPNAV_SPEED", "WPNAV_RADIUS", "RTL_ALT", "LAND_SPEED",
                          "ANGLE_MAX", "DISARM_DELAY", "FS_GCS_ENABLE", "PILOT_TKOFF_ALT", "BATT_LOW_VOLT"};

mavlink::ParamValue value(const std::string& name, float v, uint16_t index, uint16_t count = 10,
                          MavParamType type = MavParamType::Real32) {
  mavlink::ParamValue p{};
  mavlink::set_string(p.param_id, name);
  p.param_value = v;
  p.param_type = to_wire(type);
  p.param_index = index;
  p.param_count = count;
  return p;
}

mavlink::ParamValue indexed(uint16_t i) { return value(kNames[i], static_cast<float>(i) * 10.0f, i); }

// "P<i>" of 25 parameters (built with append: GCC 12 warns falsely on "P" + std::string)
mavlink::ParamValue numbered(int16_t i) {
  std::string name = "P";
  name.append(std::to_string(i));
  return value(name, 1.0f, static_cast<uint16_t>(i), 25);
}

struct Rig {
  test::WireCapture wire;
  ParamClient client{wire, ParamClient::Options{}, [this] { return now; }};
  SimTime now;

  template <class M>
  void deliver(const M& m) {
    client.on_frame(from_autopilot(m));
  }
  void advance(Duration d) {
    const SimTime end = now + d;
    while (now < end) {
      now += Duration::ms(100);
      client.poll();
    }
  }
};

TEST(ParamClient, ListCollectsEveryIndexAndReReadsMissingOnes) {
  Rig rig;
  std::vector<ParamResult> results;
  std::vector<ParamEntry> got;
  rig.client.request_list([&](const ParamResult& r, const std::vector<ParamEntry>& p) {
    results.push_back(r);
    got = p;
  });
  const auto lists = of_type<mavlink::ParamRequestList>(rig.wire.drain());
  ASSERT_EQ(lists.size(), 1u);
  EXPECT_EQ(lists[0].target_system, 1);
  EXPECT_EQ(lists[0].target_component, 1);
  for (uint16_t i = 0; i < 10; ++i) {
    if (i == 4 || i == 7) continue;  // lost on the link
    rig.now += Duration::ms(10);
    rig.deliver(indexed(i));
    if (i == 5) rig.deliver(value("RTL_ALT", 2500.0f, kNoIndex));  // someone's set echo: not a list entry
  }
  rig.advance(Duration::ms(2900));
  EXPECT_TRUE(of_type<mavlink::ParamRequestRead>(rig.wire.drain()).empty());  // still within the 3 s gap
  rig.advance(Duration::ms(200));
  auto reads = of_type<mavlink::ParamRequestRead>(rig.wire.drain());
  ASSERT_EQ(reads.size(), 2u);
  EXPECT_EQ(reads[0].param_index, 4);
  EXPECT_EQ(reads[1].param_index, 7);
  EXPECT_EQ(mavlink::get_string(reads[0].param_id), "");
  rig.deliver(indexed(4));  // index 7's answer is lost again
  rig.advance(Duration::ms(3100));
  reads = of_type<mavlink::ParamRequestRead>(rig.wire.drain());
  ASSERT_EQ(reads.size(), 1u);
  EXPECT_EQ(reads[0].param_index, 7);
  EXPECT_TRUE(results.empty());
  rig.deliver(indexed(7));
  ASSERT_EQ(results.size(), 1u);
  EXPECT_TRUE(results[0].ok()) << to_string(results[0]);
  ASSERT_EQ(got.size(), 10u);
  for (uint16_t i = 0; i < 10; ++i) {
    EXPECT_EQ(got[i].index, i);
    EXPECT_EQ(got[i].name, kNames[i]);
    EXPECT_FLOAT_EQ(got[i].value, i * 10.0f);
  }
  EXPECT_EQ(of_type<mavlink::ParamRequestList>(rig.wire.all()).size(), 1u);
  // the cache knows every parameter, with the newest value (RTL_ALT's set echo came after its list value)
  EXPECT_EQ(rig.client.cache().size(), 10u);
  EXPECT_FLOAT_EQ(rig.client.get("RTL_ALT")->value, 2500.0f);
  EXPECT_EQ(rig.client.get("RTL_ALT")->index, 3);
  EXPECT_FLOAT_EQ(got[3].value, 30.0f);  // the list itself holds what was listed
}

TEST(ParamClient, ListRequestRepeatedWhenSilentThenTimesOut) {
  Rig rig;
  std::vector<ParamResult> results;
  const ParamClient::Options o;
  rig.client.request_list([&](const ParamResult& r, const std::vector<ParamEntry>&) { results.push_back(r); });
  rig.advance(o.list_timeout * (o.list_retries + 1) - Duration::ms(200));
  EXPECT_TRUE(results.empty());
  const auto lists = of_type<mavlink::ParamRequestList>(rig.wire.all());
  EXPECT_EQ(lists.size(), static_cast<size_t>(1 + o.list_retries));
  for (const auto& l : lists) EXPECT_EQ(l.target_component, to_wire(mavlink::MavComponent::Autopilot1));
  rig.advance(Duration::ms(400));
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].code, ParamResult::Code::Timeout);
}

TEST(ParamClient, ListGivesUpOnIndexAfterFiveReads) {
  Rig rig;
  std::vector<ParamResult> results;
  rig.client.request_list([&](const ParamResult& r, const std::vector<ParamEntry>& p) {
    results.push_back(r);
    EXPECT_TRUE(p.empty());
  });
  for (uint16_t i = 0; i < 10; ++i)
    if (i != 6) rig.deliver(indexed(i));
  rig.advance(Duration::s(20));
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].code, ParamResult::Code::Incomplete);
  EXPECT_NE(results[0].detail.find("index 6"), std::string::npos) << results[0].detail;
  const auto reads = of_type<mavlink::ParamRequestRead>(rig.wire.all());
  EXPECT_EQ(reads.size(), static_cast<size_t>(ParamClient::Options{}.missing_tries));
  for (const auto& r : reads) EXPECT_EQ(r.param_index, 6);
}

TEST(ParamClient, ReReadsInBatchesOfTen) {
  Rig rig;
  std::vector<ParamResult> results;
  rig.client.request_list([&](const ParamResult& r, const std::vector<ParamEntry>&) { results.push_back(r); });
  rig.deliver(value("P0", 0.0f, 0, 25));
  rig.advance(Duration::ms(3100));
  auto reads = of_type<mavlink::ParamRequestRead>(rig.wire.drain());
  ASSERT_EQ(reads.size(), 10u);
  EXPECT_EQ(reads.front().param_index, 1);
  EXPECT_EQ(reads.back().param_index, 10);
  for (const auto& r : reads) rig.deliver(numbered(r.param_index));
  // the whole batch answered: the next batch goes out at once
  reads = of_type<mavlink::ParamRequestRead>(rig.wire.drain());
  ASSERT_EQ(reads.size(), 10u);
  EXPECT_EQ(reads.front().param_index, 11);
  for (const auto& r : reads) rig.deliver(numbered(r.param_index));
  reads = of_type<mavlink::ParamRequestRead>(rig.wire.drain());
  ASSERT_EQ(reads.size(), 4u);
  for (const auto& r : reads) rig.deliver(numbered(r.param_index));
  ASSERT_EQ(results.size(), 1u);
  EXPECT_TRUE(results[0].ok());
}

TEST(ParamClient, ReadByName) {
  Rig rig;
  std::vector<std::pair<ParamResult, ParamEntry>> got;
  rig.client.read("WPNAV_SPEED", [&](const ParamResult& r, const ParamEntry& e) { got.emplace_back(r, e); });
  const auto reads = of_type<mavlink::ParamRequestRead>(rig.wire.drain());
  ASSERT_EQ(reads.size(), 1u);
  EXPECT_EQ(mavlink::get_string(reads[0].param_id), "WPNAV_SPEED");
  EXPECT_EQ(reads[0].param_index, -1);
  rig.deliver(value("RTL_ALT", 1500.0f, 3));  // unrelated
  EXPECT_TRUE(got.empty());
  rig.deliver(value("WPNAV_SPEED", 1000.0f, 1, 10, MavParamType::Uint16));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(got[0].first.ok());
  EXPECT_FLOAT_EQ(got[0].second.value, 1000.0f);
  EXPECT_EQ(got[0].second.type, to_wire(MavParamType::Uint16));
  EXPECT_EQ(got[0].second.index, 1);
  EXPECT_FLOAT_EQ(rig.client.get("WPNAV_SPEED")->value, 1000.0f);
  EXPECT_FALSE(rig.client.get("NOPE").has_value());
}

TEST(ParamClient, SetWaitsForTheEchoAndRetries) {
  Rig rig;
  rig.deliver(value("RTL_ALT", 1500.0f, 3, 10, MavParamType::Int32));  // cached type
  std::vector<std::pair<ParamResult, ParamEntry>> got;
  rig.client.set("RTL_ALT", 2000.0f, [&](const ParamResult& r, const ParamEntry& e) { got.emplace_back(r, e); });
  auto sets = of_type<mavlink::ParamSet>(rig.wire.drain());
  ASSERT_EQ(sets.size(), 1u);
  EXPECT_EQ(mavlink::get_string(sets[0].param_id), "RTL_ALT");
  EXPECT_FLOAT_EQ(sets[0].param_value, 2000.0f);
  EXPECT_EQ(sets[0].param_type, to_wire(MavParamType::Int32));  // the cached type
  rig.advance(Duration::ms(1100));   // no echo (lost): repeated after 1000 ms (timer armed at the first poll)
  sets = of_type<mavlink::ParamSet>(rig.wire.drain());
  ASSERT_EQ(sets.size(), 1u);
  rig.deliver(value("RTL_ALT", 2000.0f, kNoIndex, 10, MavParamType::Int32));  // ArduPilot's echo has no index
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(got[0].first.ok()) << to_string(got[0].first);
  EXPECT_EQ(rig.client.get("RTL_ALT")->index, 3);  // index kept from the earlier value
  EXPECT_FLOAT_EQ(rig.client.get("RTL_ALT")->value, 2000.0f);
}

TEST(ParamClient, SetOfUnknownNameTimesOutAfterTwoRetries) {
  Rig rig;
  std::vector<ParamResult> got;
  rig.client.set("NO_SUCH_PARAM", 1.0f, [&](const ParamResult& r, const ParamEntry&) { got.push_back(r); });
  rig.client.read("RTL_ALT", [&](const ParamResult& r, const ParamEntry&) { got.push_back(r); });  // queued behind
  EXPECT_TRUE(of_type<mavlink::ParamRequestRead>(rig.wire.all()).empty());
  rig.advance(Duration::ms(2900));
  EXPECT_TRUE(got.empty());
  rig.advance(Duration::ms(200));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].code, ParamResult::Code::Timeout);
  EXPECT_EQ(of_type<mavlink::ParamSet>(rig.wire.all()).size(), static_cast<size_t>(1 + ParamClient::Options{}.set_retries));
  // the queued read goes out next
  EXPECT_EQ(of_type<mavlink::ParamRequestRead>(rig.wire.all()).size(), 1u);
  rig.deliver(value("RTL_ALT", 1500.0f, 3));
  ASSERT_EQ(got.size(), 2u);
  EXPECT_TRUE(got[1].ok());
}

// poll() skips the idle client without looking at its state: a request started from inside the callback of the one
// that just ended (while the client counts as idle for a moment) must still be polled, retried and timed out
TEST(ParamClient, SetStartedFromATimeoutCallbackIsStillPolled) {
  Rig rig;
  std::vector<ParamResult> got;
  rig.client.set("NO_SUCH_PARAM", 1.0f, [&](const ParamResult& r, const ParamEntry&) {
    got.push_back(r);
    rig.client.set("NOR_THIS", 2.0f, [&](const ParamResult& r2, const ParamEntry&) { got.push_back(r2); });
  });
  rig.advance(Duration::ms(3100));
  ASSERT_EQ(got.size(), 1u);
  rig.advance(Duration::ms(3100));
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[1].code, ParamResult::Code::Timeout);
  EXPECT_EQ(of_type<mavlink::ParamSet>(rig.wire.all()).size(),
            static_cast<size_t>(2 * (1 + ParamClient::Options{}.set_retries)));
  rig.advance(Duration::ms(5000));  // idle again: nothing more goes out
  EXPECT_EQ(of_type<mavlink::ParamSet>(rig.wire.all()).size(),
            static_cast<size_t>(2 * (1 + ParamClient::Options{}.set_retries)));
}

TEST(ParamClient, SetOfReadOnlyParameterIsRejected) {
  Rig rig;
  std::vector<std::pair<ParamResult, ParamEntry>> got;
  rig.client.set("SYSID_THISMAV", 7.0f, [&](const ParamResult& r, const ParamEntry& e) { got.emplace_back(r, e); });
  rig.deliver(value("SYSID_THISMAV", 1.0f, 0));  // a stale list value: not conclusive
  EXPECT_TRUE(got.empty());
  rig.deliver(value("SYSID_THISMAV", 1.0f, kNoIndex));  // the echo keeps the old value
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].first.code, ParamResult::Code::Rejected);
  EXPECT_FLOAT_EQ(got[0].second.value, 1.0f);
  EXPECT_NE(got[0].first.detail.find("kept 1"), std::string::npos) << got[0].first.detail;
}

TEST(ParamClient, BusyListAndValueCallback) {
  Rig rig;
  std::vector<ParamResult> results;
  std::vector<std::string> seen;
  rig.client.on_value([&](const ParamEntry& e) { seen.push_back(e.name); });
  rig.client.request_list([&](const ParamResult& r, const std::vector<ParamEntry>&) { results.push_back(r); });
  rig.client.request_list([&](const ParamResult& r, const std::vector<ParamEntry>&) { results.push_back(r); });
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].code, ParamResult::Code::Busy);
  EXPECT_TRUE(rig.client.list_in_progress());
  rig.deliver(value("X", 1.0f, 0, 1));
  ASSERT_EQ(results.size(), 2u);
  EXPECT_TRUE(results[1].ok());
  rig.client.on_frame(from_autopilot(value("Y", 1.0f, 0, 1), 1, 190));  // not from the autopilot
  EXPECT_EQ(seen, (std::vector<std::string>{"X"}));
}

}  // namespace
}  // namespace skyweave::agent
