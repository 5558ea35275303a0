#pragma once
// The Copter's one message-id -> handler table (MAVSDK's server plugins register the messages they serve the same
// way). Each service registers the messages it owns; the shell hands every accepted frame to dispatch().
#include <cstdint>
#include <functional>
#include <map>

#include "channel.hpp"
#include "skyweave/mavlink/codec.hpp"

namespace skyweave::autopilot {

class MessageRouter {
 public:
  using Handler = std::function<void(Channel&, const mavlink::Frame&)>;

  /// `sysid` is this vehicle's system id, used by on_addressed().
  explicit MessageRouter(uint8_t sysid) : sysid_(sysid) {}

  /// Registers the handler of one message id; a second handler for the same id is a programming error.
  void add(uint32_t msgid, Handler handler);
  /// fn(channel, frame, message) for every M.
  template <class M, class F>
  void on(F fn) {
    add(M::kId, [fn](Channel& ch, const mavlink::Frame& f) { fn(ch, f, *mavlink::decode<M>(f)); });
  }
  /// fn(channel, frame, message) for every M whose target_system/target_component name this vehicle (0 = any).
  template <class M, class F>
  void on_addressed(F fn) {
    add(M::kId, [this, fn](Channel& ch, const mavlink::Frame& f) {
      const M m = *mavlink::decode<M>(f);
      if (addressed_to_us(m.target_system, m.target_component)) fn(ch, f, m);
    });
  }
  /// Runs the handler of f.msgid; false (nothing done) for messages no service handles.
  bool dispatch(Channel& ch, const mavlink::Frame& f) const;
  bool handles(uint32_t msgid) const { return handlers_.count(msgid) != 0; }
  /// MAVLink addressing: system 0 is a broadcast, component 0 any component, ours is 1 (MAV_COMP_ID_AUTOPILOT1).
  bool addressed_to_us(uint8_t target_system, uint8_t target_component) const {
    return (target_system == 0 || target_system == sysid_) && (target_component == 0 || target_component == 1);
  }
  uint8_t sysid() const { return sysid_; }

 private:
  uint8_t sysid_;
  std::map<uint32_t, Handler> handlers_;
};

}  // namespace skyweave::autopilot
