#pragma once
// The Copter's MAVLink links as the services see them: one Channel per client (parser, sender, outboxes), the set
// of open channels in id order, and PerChannel<T> for state a service keeps per link (created on open, dropped on
// close). Not a public header.
#include <memory>
#include <vector>

#include "skyweave/mavlink/codec.hpp"
#include "skyweave/core/assert.hpp"
#include "skyweave/mavlink/parser.hpp"

namespace skyweave::autopilot {

/// One MAVLink client link.
struct Channel {
  /// `frames_pending`: its set's flag (ChannelSet::flush_pending), raised whenever frames go to the outbox.
  Channel(int channel_id, uint8_t sysid, bool& frames_pending)
      : id(channel_id), sender(sysid, 1), frames_pending_(&frames_pending) {}
  int id;
  mavlink::Parser parser;
  mavlink::Sender sender;
  mavlink::FrameBuffer outbox;  // frames produced during step(); moved (signed if need be) to `wire` at its end
  mavlink::FrameBuffer wire;    // what Copter::outbox() hands to the link
  std::vector<uint8_t> inbox;   // raw bytes received since the last step

  /// The outbox, for a writer about to add frames: every write goes through here (or send()), so that the set knows
  /// without looking that its outboxes hold frames.
  mavlink::FrameBuffer& outbox_to_fill() {
    *frames_pending_ = true;
    return outbox;
  }
  template <class M>
  void send(const M& msg) {
    sender.send(msg, outbox_to_fill());
  }

 private:
  bool* frames_pending_;
};

/// The open channels, in id order (ids are never reused).
class ChannelSet {
 public:
  ChannelSet() = default;
  ChannelSet(const ChannelSet&) = delete;  // its channels point at frames_pending_
  ChannelSet& operator=(const ChannelSet&) = delete;

  Channel& open(uint8_t sysid) {
    channels_.push_back(std::make_unique<Channel>(next_id_++, sysid, frames_pending_));
    return *channels_.back();
  }
  void close(int id);
  Channel* find(int id);
  /// Sends `msg` on every open channel.
  template <class M>
  void broadcast(const M& msg) {
    for (auto& ch : channels_) ch->send(msg);
  }
  template <class F>
  void for_each(F&& fn) {
    for (auto& ch : channels_) fn(*ch);
  }
  /// Calls flush(channel) on every open channel when any frames went to an outbox since the last call, else
  /// nothing: most flight-controller loops send nothing, and then the channels (separate heap objects) are not
  /// touched at all (issue 12: two cache misses a loop at 1000 MAVs).
  template <class F>
  void flush_pending(F&& flush) {
    if (!frames_pending_) {
#ifndef NDEBUG  // the walk the flag saves: only debug and sanitizer builds check that no writer bypassed it
      SKYWEAVE_ASSERT(no_frames_pending(), "frames went to an outbox without Channel::outbox_to_fill()");
#endif
      return;
    }
    frames_pending_ = false;
    for (auto& ch : channels_) flush(*ch);
  }

 private:
  bool no_frames_pending() const;
  std::vector<std::unique_ptr<Channel>> channels_;
  int next_id_ = 0;
  bool frames_pending_ = false;
};

/// A service's state for each open channel, by channel id. Ids are small and never reused (ChannelSet), so a slot
/// per id: find() is an index, not a tree walk, and it runs several times a loop. Slots keep their address.
template <class T>
class PerChannel {
 public:
  T& open(int id) {
    SKYWEAVE_ASSERT(id >= 0, "channel ids start at 0");
    const auto slot = static_cast<size_t>(id);
    if (slot >= slots_.size()) slots_.resize(slot + 1);
    if (!slots_[slot]) slots_[slot] = std::make_unique<T>();
    return *slots_[slot];
  }
  void close(int id) {
    if (id >= 0 && static_cast<size_t>(id) < slots_.size()) slots_[static_cast<size_t>(id)].reset();
  }
  T* find(int id) {
    return id >= 0 && static_cast<size_t>(id) < slots_.size() ? slots_[static_cast<size_t>(id)].get() : nullptr;
  }
  const T* find(int id) const {
    return id >= 0 && static_cast<size_t>(id) < slots_.size() ? slots_[static_cast<size_t>(id)].get() : nullptr;
  }
  /// Calls fn(id, state) in channel-id order.
  template <class F>
  void for_each(F&& fn) {
    for (size_t i = 0; i < slots_.size(); ++i) {
      if (slots_[i]) fn(static_cast<int>(i), *slots_[i]);
    }
  }

 private:
  std::vector<std::unique_ptr<T>> slots_;
};

}  // namespace skyweave::autopilot
