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
  Channel(int channel_id, uint8_t sysid) : id(channel_id), sender(sysid, 1) {}
  int id;
  mavlink::Parser parser;
  mavlink::Sender sender;
  mavlink::FrameBuffer outbox;  // frames produced during step(); moved (signed if need be) to `wire` at its end
  mavlink::FrameBuffer wire;    // what Copter::outbox() hands to the link
  std::vector<uint8_t> inbox;   // raw bytes received since the last step

  template <class M>
  void send(const M& msg) {
    sender.send(msg, outbox);
  }
};

/// The open channels, in id order (ids are never reused).
class ChannelSet {
 public:
  Channel& open(uint8_t sysid) {
    channels_.push_back(std::make_unique<Channel>(next_id_++, sysid));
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

 private:
  std::vector<std::unique_ptr<Channel>> channels_;
  int next_id_ = 0;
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
