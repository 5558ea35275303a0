// The shell's set of open links: flush_pending() visits the channels only after frames went to an outbox, and then
// every open channel once; sends, broadcasts and the outbox_to_fill() writers all count.
#include "channel.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "skyweave/mavlink/messages.hpp"

namespace skyweave::autopilot {
namespace {

std::vector<int> flushed_ids(ChannelSet& channels) {
  std::vector<int> ids;
  channels.flush_pending([&](Channel& ch) {
    ids.push_back(ch.id);
    ch.outbox.clear();
  });
  return ids;
}

TEST(ChannelSet, FlushPendingVisitsNoChannelWhileNothingWasSent) {
  ChannelSet channels;
  channels.open(1);
  channels.open(1);
  EXPECT_TRUE(flushed_ids(channels).empty());
}

TEST(ChannelSet, FlushPendingVisitsEveryChannelOnceAfterAnySend) {
  ChannelSet channels;
  channels.open(1);
  Channel& second = channels.open(1);
  second.send(mavlink::Heartbeat{});
  EXPECT_EQ(flushed_ids(channels), (std::vector<int>{0, 1}));
  EXPECT_TRUE(flushed_ids(channels).empty()) << "the flag is lowered by the flush";

  channels.broadcast(mavlink::Heartbeat{});
  EXPECT_EQ(flushed_ids(channels), (std::vector<int>{0, 1}));
}

TEST(ChannelSet, OutboxToFillRaisesTheFlagForWritersThatEncodeThemselves) {
  ChannelSet channels;
  Channel& ch = channels.open(1);
  ch.sender.send(mavlink::Heartbeat{}, ch.outbox_to_fill());
  EXPECT_FALSE(ch.outbox.empty());
  EXPECT_EQ(flushed_ids(channels), (std::vector<int>{0}));
}

TEST(ChannelSet, ClosedChannelsAreNotFlushed) {
  ChannelSet channels;
  channels.open(1);
  Channel& second = channels.open(1);
  channels.open(1);
  second.send(mavlink::Heartbeat{});
  second.outbox.clear();
  channels.close(1);
  EXPECT_EQ(flushed_ids(channels), (std::vector<int>{0, 2}));
}

#ifndef NDEBUG
// A writer that bypasses outbox_to_fill() would leave frames unsent; debug and sanitizer builds abort on it.
TEST(ChannelSetDeathTest, AFrameWrittenPastTheFlagAborts) {
  ChannelSet channels;
  Channel& ch = channels.open(1);
  ch.sender.send(mavlink::Heartbeat{}, ch.outbox);
  EXPECT_DEATH(flushed_ids(channels), "without Channel::outbox_to_fill");
}
#endif

}  // namespace
}  // namespace skyweave::autopilot
