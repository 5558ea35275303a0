// The shell's message-id -> handler table, without a Copter: frames go to the handler of their id only, addressed
// handlers see only frames for this vehicle, and per-channel state follows open/close.
#include "message_router.hpp"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "skyweave/mavlink/parser.hpp"

namespace skyweave::autopilot {
namespace {

/// Encodes `m` as sender 255/190 and parses it back into a frame.
template <class M>
mavlink::Frame frame_of(const M& m) {
  mavlink::Sender tx(255, 190);
  mavlink::FrameBuffer fb;
  tx.send(m, fb);
  mavlink::Parser parser;
  std::vector<mavlink::Frame> frames;
  parser.feed(fb.bytes(), [&](const mavlink::Frame& f) { frames.push_back(f); });
  EXPECT_EQ(frames.size(), 1u);
  return frames.at(0);
}

mavlink::ParamSet param_set(uint8_t target_system, uint8_t target_component) {
  mavlink::ParamSet m;
  m.target_system = target_system;
  m.target_component = target_component;
  m.param_value = 7.0f;
  return m;
}

TEST(MessageRouter, DispatchesByMessageIdOnly) {
  MessageRouter router(3);
  ChannelSet channels;
  Channel& ch = channels.open(3);
  std::vector<uint32_t> seen;
  router.on<mavlink::Heartbeat>([&](Channel& c, const mavlink::Frame& f, const mavlink::Heartbeat& m) {
    EXPECT_EQ(&c, &ch);
    EXPECT_EQ(f.sysid, 255);
    EXPECT_EQ(m.custom_mode, 4u);
    seen.push_back(f.msgid);
  });
  mavlink::Heartbeat hb;
  hb.custom_mode = 4;
  EXPECT_TRUE(router.dispatch(ch, frame_of(hb)));
  EXPECT_FALSE(router.dispatch(ch, frame_of(mavlink::Attitude{})));  // nobody registered ATTITUDE
  EXPECT_EQ(seen, std::vector<uint32_t>{mavlink::Heartbeat::kId});
  EXPECT_TRUE(router.handles(mavlink::Heartbeat::kId));
  EXPECT_FALSE(router.handles(mavlink::Attitude::kId));
}

TEST(MessageRouter, AddressedHandlersSeeOnlyFramesForThisVehicle) {
  MessageRouter router(3);
  ChannelSet channels;
  Channel& ch = channels.open(3);
  int handled = 0;
  router.on_addressed<mavlink::ParamSet>([&](Channel&, const mavlink::Frame&, const mavlink::ParamSet& m) {
    EXPECT_FLOAT_EQ(m.param_value, 7.0f);
    ++handled;
  });
  EXPECT_TRUE(router.dispatch(ch, frame_of(param_set(3, 1))));
  EXPECT_TRUE(router.dispatch(ch, frame_of(param_set(0, 0))));  // broadcast
  EXPECT_TRUE(router.dispatch(ch, frame_of(param_set(3, 0))));  // any component
  EXPECT_TRUE(router.dispatch(ch, frame_of(param_set(4, 1))));  // another vehicle: routed, then ignored
  EXPECT_TRUE(router.dispatch(ch, frame_of(param_set(3, 2))));  // another component of ours
  EXPECT_EQ(handled, 3);
}

TEST(ChannelSet, IdsAreNeverReusedAndBroadcastReachesOpenChannels) {
  ChannelSet channels;
  const int a = channels.open(1).id;
  const int b = channels.open(1).id;
  channels.close(a);
  const int c = channels.open(1).id;
  EXPECT_EQ(a, 0);
  EXPECT_EQ(b, 1);
  EXPECT_EQ(c, 2);
  EXPECT_EQ(channels.find(a), nullptr);
  channels.broadcast(mavlink::Heartbeat{});
  EXPECT_FALSE(channels.find(b)->outbox.empty());
  EXPECT_FALSE(channels.find(c)->outbox.empty());

  PerChannel<int> state;
  state.open(b) = 5;
  state.open(c) = 6;
  state.close(b);
  EXPECT_EQ(state.find(b), nullptr);
  ASSERT_NE(state.find(c), nullptr);
  EXPECT_EQ(*state.find(c), 6);
}

TEST(PerChannel, SlotsByIdVisitedInIdOrderAndUnknownIdsIgnored) {
  PerChannel<int> state;
  state.open(3) = 30;
  state.open(0) = 0;
  state.open(1) = 10;
  int* three = state.find(3);
  state.open(7) = 70;  // growing the slot table keeps earlier slots where they are
  EXPECT_EQ(state.find(3), three);
  EXPECT_EQ(state.open(1), 10);  // opening an open id keeps its state
  state.close(0);
  state.close(42);  // never opened: ignored
  state.close(-1);
  EXPECT_EQ(state.find(2), nullptr);
  EXPECT_EQ(state.find(-1), nullptr);
  EXPECT_EQ(state.find(8), nullptr);
  std::vector<std::pair<int, int>> seen;
  state.for_each([&](int id, int& v) { seen.emplace_back(id, v); });
  EXPECT_EQ(seen, (std::vector<std::pair<int, int>>{{1, 10}, {3, 30}, {7, 70}}));
}

}  // namespace
}  // namespace skyweave::autopilot
