#pragma once
// Test doubles for the MAVLink protocol clients: a transport that records what the client sent, and frames "from
// the autopilot" built by the real encoder, so only MAVLink crosses between a test's scripted autopilot and the client.
#include <optional>
#include <span>
#include <vector>

#include "skyweave/agent/mcu.hpp"
#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/messages.hpp"
#include "skyweave/mavlink/parser.hpp"

namespace skyweave::agent::test {

class WireCapture : public MavlinkTransport {
 public:
  void write(std::span<const uint8_t> bytes) override {
    parser_.feed(bytes, [&](const mavlink::Frame& f) { frames_.push_back(f); });
  }
  /// Frames sent since the last drain().
  std::vector<mavlink::Frame> drain() {
    std::vector<mavlink::Frame> out(frames_.begin() + static_cast<std::ptrdiff_t>(cursor_), frames_.end());
    cursor_ = frames_.size();
    return out;
  }
  const std::vector<mavlink::Frame>& all() const { return frames_; }

 private:
  mavlink::Parser parser_;
  std::vector<mavlink::Frame> frames_;
  size_t cursor_ = 0;
};

/// Every message of type M among `frames`.
template <class M>
std::vector<M> of_type(const std::vector<mavlink::Frame>& frames) {
  std::vector<M> out;
  for (const auto& f : frames)
    if (auto m = mavlink::decode<M>(f)) out.push_back(*m);
  return out;
}

/// A frame as the autopilot (sysid 1, compid 1 unless given) would send it.
template <class M>
mavlink::Frame from_autopilot(const M& msg, uint8_t sysid = 1, uint8_t compid = 1) {
  static uint8_t seq = 0;
  const auto bytes = mavlink::encode(msg, mavlink::Header{sysid, compid, seq++});
  return *mavlink::parse_frame(bytes);
}

}  // namespace skyweave::agent::test
