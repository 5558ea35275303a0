// MissionClient against a scripted autopilot: only MAVLink frames cross the transport.
#include "skyweave/mission/mission_wire.hpp"
#include "skyweave/agent/mission_client.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "protocol_test_support.hpp"
#include "skyweave/mavlink/enums.hpp"

namespace skyweave::agent {
namespace {

using mavlink::MavCmd;
using mavlink::MavFrame;

using mavlink::MavMissionResult;
using mavlink::MavMissionType;
using mavlink::to_wire;
using mission::MissionItem;
using test::from_autopilot;
using test::of_type;

constexpr uint8_t kRelAlt = to_wire(mavlink::MavFrame::GlobalRelativeAlt);
constexpr uint8_t kOwnCompid = MissionClient::Options{}.own_compid;  // the client's identity on the link

mission::MissionPlan square_plan() {
  mission::MissionPlan p;
  p.items.push_back(mission::make_home_item(43.000755, -78.776023, 180.0));
  p.items.push_back(
      mission::make_item(to_wire(MavCmd::NavTakeoff), kRelAlt, 43.000755, -78.776023, 10.0, {0, 0, 0, NAN}));
  p.items.push_back(
      mission::make_item(to_wire(MavCmd::NavWaypoint), kRelAlt, 43.0011151, -78.776023, 10.0, {2, 0, 0, NAN}));
  p.items.push_back(mission::make_item(to_wire(MavCmd::NavWaypoint), kRelAlt, 43.0011151, -78.7755324, 10.0));
  p.items.push_back(mission::make_item(to_wire(MavCmd::NavLand), kRelAlt, 43.000755, -78.776023, 0.0));
  mission::renumber(p.items);
  return p;
}

struct Rig {
  test::WireCapture wire;
  MissionClient client{wire, MissionClient::Options{}, [this] { return now; }};
  SimTime now;
  std::vector<MissionResult> results;

  MissionClient::ResultCallback record() {
    return [this](const MissionResult& r) { results.push_back(r); };
  }
  template <class M>
  void deliver(const M& m) {
    client.on_frame(from_autopilot(m));
  }
  /// Advances time in 100 ms ticks, polling the client.
  void advance(Duration d) {
    const SimTime end = now + d;
    while (now < end) {
      now += Duration::ms(100);
      client.poll();
    }
  }
};

mavlink::MissionRequest request(uint16_t seq) {
  mavlink::MissionRequest r{};
  r.target_system = 1;
  r.target_component = kOwnCompid;
  r.seq = seq;
  return r;
}

mavlink::MissionRequestInt request_int(uint16_t seq) {
  mavlink::MissionRequestInt r{};
  r.target_system = 1;
  r.target_component = kOwnCompid;
  r.seq = seq;
  return r;
}

mavlink::MissionAck ack(MavMissionResult result, MavMissionType mission_type = MavMissionType::Mission) {
  mavlink::MissionAck a{};
  a.target_system = 1;
  a.target_component = kOwnCompid;
  a.type = to_wire(result);
  a.mission_type = to_wire(mission_type);
  return a;
}

TEST(MissionClient, UploadAnswersEachRequestWithItemInt) {
  Rig rig;
  const auto plan = square_plan();
  rig.client.upload(plan, rig.record());
  auto sent = rig.wire.drain();
  const auto counts = of_type<mavlink::MissionCount>(sent);
  ASSERT_EQ(counts.size(), 1u);
  EXPECT_EQ(counts[0].count, 5);
  EXPECT_EQ(counts[0].target_system, 1);
  EXPECT_EQ(counts[0].target_component, 1);
  EXPECT_EQ(counts[0].mission_type, to_wire(MavMissionType::Mission));

  // ArduPilot asks with the legacy MISSION_REQUEST; other autopilots with _INT: both get MISSION_ITEM_INT
  for (uint16_t seq = 0; seq < 5; ++seq) {
    rig.now += Duration::ms(20);
    if (seq % 2 == 0) rig.deliver(request(seq));
    else rig.deliver(request_int(seq));
    sent = rig.wire.drain();
    const auto items = of_type<mavlink::MissionItemInt>(sent);
    ASSERT_EQ(items.size(), 1u) << "seq " << seq;
    EXPECT_TRUE(of_type<mavlink::MissionItem>(sent).empty());
    EXPECT_EQ(items[0].target_system, 1);
    EXPECT_EQ(items[0].target_component, 1);
    EXPECT_EQ(mission::from_wire(items[0]), plan.items[seq]);
  }
  EXPECT_TRUE(rig.results.empty());
  rig.deliver(ack(MavMissionResult::Accepted));
  ASSERT_EQ(rig.results.size(), 1u);
  EXPECT_TRUE(rig.results[0].ok()) << to_string(rig.results[0]);
  EXPECT_FALSE(rig.client.busy());
  // nothing more is sent afterwards
  rig.advance(Duration::s(20));
  EXPECT_TRUE(rig.wire.drain().empty());
  EXPECT_EQ(rig.results.size(), 1u);
}

TEST(MissionClient, LostRequestIsReRequestedByTheVehicle) {
  Rig rig;
  const auto plan = square_plan();
  rig.client.upload(plan, rig.record());
  rig.wire.drain();
  rig.deliver(request(0));
  ASSERT_EQ(of_type<mavlink::MissionItemInt>(rig.wire.drain()).size(), 1u);
  // the vehicle's MISSION_REQUEST 1 is lost; it re-requests after 1000 ms (ArduPilot) and the client waits quietly
  rig.advance(Duration::ms(1000));
  EXPECT_TRUE(rig.wire.drain().empty());
  rig.deliver(request(1));
  auto items = of_type<mavlink::MissionItemInt>(rig.wire.drain());
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0].seq, 1);
  // and a lost item: the vehicle asks for seq 2 again
  rig.deliver(request(2));
  rig.wire.drain();
  rig.advance(Duration::ms(1000));
  rig.deliver(request(2));
  items = of_type<mavlink::MissionItemInt>(rig.wire.drain());
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(mission::from_wire(items[0]), plan.items[2]);
  for (uint16_t seq = 3; seq < 5; ++seq) rig.deliver(request(seq));
  rig.deliver(ack(MavMissionResult::Accepted));
  ASSERT_EQ(rig.results.size(), 1u);
  EXPECT_TRUE(rig.results[0].ok()) << to_string(rig.results[0]);
  EXPECT_EQ(of_type<mavlink::MissionCount>(rig.wire.all()).size(), 1u);  // never re-sent
}

TEST(MissionClient, WrongSeqIsAnsweredWithTheItemAskedFor) {
  Rig rig;
  const auto plan = square_plan();
  rig.client.upload(plan, rig.record());
  rig.wire.drain();
  for (uint16_t seq : {0, 2, 1, 1, 0, 3, 4}) {
    rig.deliver(request_int(seq));
    const auto items = of_type<mavlink::MissionItemInt>(rig.wire.drain());
    ASSERT_EQ(items.size(), 1u);
    EXPECT_EQ(items[0].seq, seq);
    EXPECT_EQ(mission::from_wire(items[0]), plan.items[seq]);
  }
  rig.deliver(ack(MavMissionResult::Accepted));
  ASSERT_EQ(rig.results.size(), 1u);
  EXPECT_TRUE(rig.results[0].ok());
}

TEST(MissionClient, AckErrorIsSurfaced) {
  Rig rig;
  rig.client.upload(square_plan(), rig.record());
  rig.deliver(ack(MavMissionResult::NoSpace));
  ASSERT_EQ(rig.results.size(), 1u);
  EXPECT_EQ(rig.results[0].code, MissionResult::Code::Rejected);
  EXPECT_EQ(rig.results[0].ack, to_wire(MavMissionResult::NoSpace));
  EXPECT_NE(to_string(rig.results[0]).find("NoSpace"), std::string::npos) << to_string(rig.results[0]);

  // mid-transfer error (the vehicle saw an item it did not ask for)
  rig.client.upload(square_plan(), rig.record());
  rig.deliver(request(0));
  rig.deliver(request(1));
  rig.deliver(ack(MavMissionResult::InvalidSequence));
  ASSERT_EQ(rig.results.size(), 2u);
  EXPECT_EQ(rig.results[1].code, MissionResult::Code::Rejected);
  EXPECT_EQ(rig.results[1].ack, to_wire(MavMissionResult::InvalidSequence));
  EXPECT_FALSE(rig.client.busy());

  // an ACCEPTED before every item was requested is a protocol error, not a success
  rig.client.upload(square_plan(), rig.record());
  rig.deliver(request(0));
  rig.deliver(ack(MavMissionResult::Accepted));
  ASSERT_EQ(rig.results.size(), 3u);
  EXPECT_EQ(rig.results[2].code, MissionResult::Code::ProtocolError);
}

TEST(MissionClient, UploadRepeatsCountThenTimesOut) {
  Rig rig;
  const MissionClient::Options o;
  const Duration give_up = o.timeout * (o.max_retries + 1);  // each of 1 + max_retries sends waits one timeout
  rig.client.upload(square_plan(), rig.record());
  rig.advance(give_up - Duration::ms(200));
  EXPECT_TRUE(rig.results.empty());
  rig.advance(Duration::ms(400));
  ASSERT_EQ(rig.results.size(), 1u);
  EXPECT_EQ(rig.results[0].code, MissionResult::Code::Timeout);
  const auto sent = rig.wire.all();
  EXPECT_EQ(of_type<mavlink::MissionCount>(sent).size(), static_cast<size_t>(1 + o.max_retries));
  const auto acks = of_type<mavlink::MissionAck>(sent);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].type, to_wire(MavMissionResult::OperationCancelled));  // tells the vehicle to stop waiting
}

// poll() skips an idle client without looking at its state: an upload started from the callback of the one that
// just timed out must still be polled, repeated and timed out
TEST(MissionClient, UploadStartedFromATimeoutCallbackIsStillPolled) {
  Rig rig;
  const MissionClient::Options o;
  const Duration give_up = o.timeout * (o.max_retries + 1);
  std::vector<MissionResult> results;
  rig.client.upload(square_plan(), [&](const MissionResult& r) {
    results.push_back(r);
    rig.client.upload(square_plan(), [&](const MissionResult& r2) { results.push_back(r2); });
  });
  rig.advance(give_up + Duration::ms(200));
  ASSERT_EQ(results.size(), 1u);
  rig.advance(give_up);
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[1].code, MissionResult::Code::Timeout);
  EXPECT_EQ(of_type<mavlink::MissionCount>(rig.wire.all()).size(), static_cast<size_t>(2 * (1 + o.max_retries)));
}

// Timers run on the agent's clock from the instant the client sends, also when that is between frames.
TEST(MissionClient, CountIsRepeatedOneTimeoutAfterTheSendInstant) {
  Rig rig;
  const MissionClient::Options o;
  rig.deliver(request(0));  // a frame at t = 0 (ignored: no transfer runs)
  rig.now = SimTime() + Duration::ms(650);
  rig.client.upload(square_plan(), rig.record());
  ASSERT_EQ(of_type<mavlink::MissionCount>(rig.wire.drain()).size(), 1u);
  rig.now += o.timeout - Duration::ms(1);
  rig.client.poll();
  EXPECT_TRUE(of_type<mavlink::MissionCount>(rig.wire.drain()).empty());
  rig.now += Duration::ms(1);
  rig.client.poll();
  EXPECT_EQ(of_type<mavlink::MissionCount>(rig.wire.drain()).size(), 1u);
}

TEST(MissionClient, VehicleSilentAfterItemTimesOut) {
  Rig rig;
  rig.client.upload(square_plan(), rig.record());
  rig.deliver(request(0));
  rig.deliver(request(1));
  rig.advance(Duration::s(10));
  ASSERT_EQ(rig.results.size(), 1u);
  EXPECT_EQ(rig.results[0].code, MissionResult::Code::Timeout);
  EXPECT_NE(rig.results[0].detail.find("after item 1"), std::string::npos) << rig.results[0].detail;
  EXPECT_EQ(of_type<mavlink::MissionItemInt>(rig.wire.all()).size(), 2u);  // nothing unsolicited
}

TEST(MissionClient, RequestBeyondCountIsProtocolError) {
  Rig rig;
  rig.client.upload(square_plan(), rig.record());
  rig.deliver(request(7));
  ASSERT_EQ(rig.results.size(), 1u);
  EXPECT_EQ(rig.results[0].code, MissionResult::Code::ProtocolError);
  const auto acks = of_type<mavlink::MissionAck>(rig.wire.all());
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].type, to_wire(MavMissionResult::OperationCancelled));
}

TEST(MissionClient, IgnoresFramesForOthers) {
  Rig rig;
  rig.client.upload(square_plan(), rig.record());
  rig.wire.drain();
  auto other = request(0);
  other.target_component = to_wire(mavlink::MavComponent::MissionPlanner);  // a ground station's request
  rig.deliver(other);
  rig.client.on_frame(from_autopilot(request(0), 2, 1));  // another vehicle
  auto fence = request(0);
  fence.mission_type = to_wire(MavMissionType::Fence);
  rig.deliver(fence);
  EXPECT_TRUE(rig.wire.drain().empty());
  rig.deliver(request(0));
  EXPECT_EQ(of_type<mavlink::MissionItemInt>(rig.wire.drain()).size(), 1u);
}

TEST(MissionClient, BusyWhileATransferRuns) {
  Rig rig;
  rig.client.upload(square_plan(), rig.record());
  rig.client.clear(rig.record());
  ASSERT_EQ(rig.results.size(), 1u);
  EXPECT_EQ(rig.results[0].code, MissionResult::Code::Busy);
  EXPECT_TRUE(rig.client.busy());
  rig.wire.drain();
  rig.client.cancel();
  ASSERT_EQ(rig.results.size(), 2u);
  EXPECT_EQ(rig.results[1].code, MissionResult::Code::Cancelled);
  EXPECT_FALSE(rig.client.busy());
  const auto acks = of_type<mavlink::MissionAck>(rig.wire.drain());  // the vehicle is told to stop waiting
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].type, to_wire(MavMissionResult::OperationCancelled));
  EXPECT_EQ(acks[0].target_system, 1);
  EXPECT_EQ(acks[0].target_component, to_wire(mavlink::MavComponent::Autopilot1));
  rig.advance(Duration::s(20));  // and nothing of the abandoned upload is repeated
  EXPECT_TRUE(rig.wire.drain().empty());
  EXPECT_EQ(rig.results.size(), 2u);
}

TEST(MissionClient, UploadsFenceItemsWithTheirType) {
  Rig rig;
  mission::GeoFence fence;
  fence.circles.push_back({{43.0, -78.7}, 100.0, true});
  rig.client.upload_items(mission::fence_items(fence), to_wire(MavMissionType::Fence), rig.record());
  const auto counts = of_type<mavlink::MissionCount>(rig.wire.drain());
  ASSERT_EQ(counts.size(), 1u);
  EXPECT_EQ(counts[0].mission_type, to_wire(MavMissionType::Fence));
  auto r = request_int(0);
  r.mission_type = to_wire(MavMissionType::Fence);
  rig.deliver(r);
  const auto items = of_type<mavlink::MissionItemInt>(rig.wire.drain());
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0].mission_type, to_wire(MavMissionType::Fence));
  EXPECT_EQ(items[0].command, to_wire(MavCmd::NavFenceCircleInclusion));
  rig.deliver(ack(MavMissionResult::Accepted, MavMissionType::Fence));
  ASSERT_EQ(rig.results.size(), 1u);
  EXPECT_TRUE(rig.results[0].ok());
}

mavlink::MissionItemInt wire_item(const MissionItem& it) {
  mavlink::MissionItemInt m{};
  m.target_system = 1;
  m.target_component = kOwnCompid;
  m.seq = it.seq;
  m.frame = it.frame;
  m.command = it.command;
  m.current = it.current;
  m.autocontinue = it.autocontinue;
  m.param1 = it.param1;
  m.param2 = it.param2;
  m.param3 = it.param3;
  m.param4 = it.param4;
  m.x = it.x;
  m.y = it.y;
  m.z = it.z;
  return m;
}

TEST(MissionClient, DownloadRequestsEachItemAndRecoversALostOne) {
  Rig rig;
  const auto plan = square_plan();
  std::vector<MissionResult> results;
  std::vector<MissionItem> got;
  rig.client.download([&](const MissionResult& r, std::vector<MissionItem> items) {
    results.push_back(r);
    got = std::move(items);
  });
  ASSERT_EQ(of_type<mavlink::MissionRequestList>(rig.wire.drain()).size(), 1u);
  // the COUNT is lost: REQUEST_LIST is repeated after 1.5 s
  rig.advance(Duration::ms(1600));
  ASSERT_EQ(of_type<mavlink::MissionRequestList>(rig.wire.drain()).size(), 1u);
  mavlink::MissionCount c{};
  c.target_system = 1;
  c.target_component = kOwnCompid;
  c.count = 5;
  rig.deliver(c);
  for (uint16_t seq = 0; seq < 5; ++seq) {
    auto reqs = of_type<mavlink::MissionRequestInt>(rig.wire.drain());
    ASSERT_EQ(reqs.size(), 1u);
    EXPECT_EQ(reqs[0].seq, seq);
    if (seq == 2) {  // this item is lost: the client asks again
      rig.advance(Duration::ms(1600));
      reqs = of_type<mavlink::MissionRequestInt>(rig.wire.drain());
      ASSERT_EQ(reqs.size(), 1u);
      EXPECT_EQ(reqs[0].seq, 2);
    }
    rig.deliver(wire_item(plan.items[seq]));
    if (seq == 3) rig.deliver(wire_item(plan.items[3]));  // a duplicate is ignored
  }
  const auto acks = of_type<mavlink::MissionAck>(rig.wire.drain());
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].type, to_wire(MavMissionResult::Accepted));
  ASSERT_EQ(results.size(), 1u);
  EXPECT_TRUE(results[0].ok()) << to_string(results[0]);
  EXPECT_EQ(got, plan.items);
}

TEST(MissionClient, DownloadOfEmptyMissionAndVehicleError) {
  Rig rig;
  std::vector<MissionResult> results;
  auto cb = [&](const MissionResult& r, std::vector<MissionItem> items) {
    results.push_back(r);
    EXPECT_TRUE(items.empty());
  };
  rig.client.download(cb);
  mavlink::MissionCount c{};
  c.target_system = 1;
  c.target_component = kOwnCompid;
  rig.deliver(c);
  ASSERT_EQ(results.size(), 1u);
  EXPECT_TRUE(results[0].ok());
  const auto acks = of_type<mavlink::MissionAck>(rig.wire.drain());  // the download is closed with ACCEPTED
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].type, to_wire(MavMissionResult::Accepted));
  EXPECT_TRUE(of_type<mavlink::MissionRequestInt>(rig.wire.all()).empty());  // nothing to request

  rig.client.download(cb);
  rig.deliver(ack(MavMissionResult::Denied));  // e.g. an upload is in progress on the vehicle
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[1].code, MissionResult::Code::Rejected);
  EXPECT_EQ(results[1].ack, to_wire(MavMissionResult::Denied));
}

TEST(MissionClient, ClearAndSetCurrent) {
  Rig rig;
  rig.client.clear(rig.record());
  ASSERT_EQ(of_type<mavlink::MissionClearAll>(rig.wire.drain()).size(), 1u);
  rig.advance(Duration::ms(1600));  // lost: repeated
  ASSERT_EQ(of_type<mavlink::MissionClearAll>(rig.wire.drain()).size(), 1u);
  rig.deliver(ack(MavMissionResult::Accepted));
  ASSERT_EQ(rig.results.size(), 1u);
  EXPECT_TRUE(rig.results[0].ok());

  rig.client.set_current(3, rig.record());
  const auto sets = of_type<mavlink::MissionSetCurrent>(rig.wire.drain());
  ASSERT_EQ(sets.size(), 1u);
  EXPECT_EQ(sets[0].seq, 3);
  mavlink::MissionCurrent mc{};
  mc.seq = 1;  // an old report does not complete it
  rig.deliver(mc);
  EXPECT_EQ(rig.results.size(), 1u);
  mc.seq = 3;
  rig.deliver(mc);
  ASSERT_EQ(rig.results.size(), 2u);
  EXPECT_TRUE(rig.results[1].ok());

  rig.wire.drain();
  rig.client.set_current(9, rig.record());  // the vehicle never moves there
  rig.advance(Duration::s(10));
  ASSERT_EQ(rig.results.size(), 3u);
  EXPECT_EQ(rig.results[2].code, MissionResult::Code::Timeout);
  const auto sets_9 = of_type<mavlink::MissionSetCurrent>(rig.wire.drain());
  EXPECT_EQ(sets_9.size(), static_cast<size_t>(1 + MissionClient::Options{}.max_retries));
  for (const auto& m : sets_9) EXPECT_EQ(m.seq, 9);
}

TEST(MissionClient, TracksCurrentAndReached) {
  Rig rig;
  std::vector<uint16_t> current, reached;
  rig.client.on_current([&](uint16_t s) { current.push_back(s); });
  rig.client.on_item_reached([&](uint16_t s) { reached.push_back(s); });
  EXPECT_FALSE(rig.client.current_seq().has_value());
  mavlink::MissionCurrent mc{};
  mc.seq = 1;
  mc.total = 6;
  mc.mission_state = to_wire(mavlink::MissionState::Active);
  rig.deliver(mc);
  rig.deliver(mc);  // repeats do not call back
  mc.seq = 2;
  rig.deliver(mc);
  mavlink::MissionItemReached r{};
  r.seq = 1;
  rig.deliver(r);
  rig.client.on_frame(from_autopilot(r, 3, 1));  // another vehicle's
  EXPECT_EQ(current, (std::vector<uint16_t>{1, 2}));
  EXPECT_EQ(reached, (std::vector<uint16_t>{1}));
  EXPECT_EQ(rig.client.current_seq(), 2);
  EXPECT_EQ(rig.client.total(), 6);
  EXPECT_EQ(rig.client.mission_state(), to_wire(mavlink::MissionState::Active));
  EXPECT_EQ(rig.client.last_reached(), 1);
}

}  // namespace
}  // namespace skyweave::agent
