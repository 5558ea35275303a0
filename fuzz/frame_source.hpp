#pragma once
// Turns fuzz input into well-formed MAVLink 2 frames of the messages skyweave knows. Hand-written because random
// bytes almost never carry a valid CRC_EXTRA checksum: fed raw, they stop in the parser and the handlers behind it
// (the flight controller's services, the MCU's clients) would never see a frame. Each record is
//   [message index] [sysid] [compid] [payload length] [payload bytes...]
// and the payload is whatever the fuzzer wrote (zero-extended to the message's length, MAVLink 2 truncation
// applied by the encoder), so every field value, including out-of-range ones, is reachable.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "skyweave/mavlink/codec.hpp"

namespace skyweave::fuzz {

class FrameSource {
 public:
  explicit FrameSource(std::span<const uint8_t> data) : data_(data) {}

  bool empty() const { return pos_ >= data_.size(); }
  uint8_t byte() { return empty() ? 0 : data_[pos_++]; }

  /// The next frame's bytes (empty when the input is used up).
  std::vector<uint8_t> next_frame() {
    if (data_.size() - pos_ < 4) {
      pos_ = data_.size();
      return {};
    }
    const auto messages = mavlink::all_messages();
    const mavlink::MessageInfo& info = messages[byte() % messages.size()];
    mavlink::Header h;
    h.sysid = byte();
    h.compid = byte();
    h.seq = seq_++;
    const size_t want = byte() % (info.full_len + 1u);
    std::vector<uint8_t> frame(mavlink::kMaxFrameBytes, 0);
    const size_t n = std::min(want, data_.size() - pos_);
    std::memcpy(frame.data() + 10, data_.data() + pos_, n);
    pos_ += n;
    frame.resize(mavlink::detail::finish_v2(frame.data(), info.full_len, h, info.id, info.crc_extra));
    return frame;
  }

 private:
  std::span<const uint8_t> data_;
  size_t pos_ = 0;
  uint8_t seq_ = 0;
};

}  // namespace skyweave::fuzz
