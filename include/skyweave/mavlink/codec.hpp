#pragma once
// Encoding and decoding of the messages in messages.hpp, the message registry (id -> CRC_EXTRA, lengths) and Sender.
// v2 frames are zero-truncated (never below one payload byte); decode zero-fills short payloads and ignores extra
// bytes. No heap allocation except the std::vector convenience overload of encode().
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "skyweave/mavlink/frame.hpp"
#include "skyweave/mavlink/messages.hpp"

namespace skyweave::mavlink {

/// Sender identity and sequence number written into a frame header.
struct Header {
  uint8_t sysid = 1;
  uint8_t compid = 1;
  uint8_t seq = 0;
};

/// What a receiver needs to know about a message id to check and decode its frames.
struct MessageInfo {
  uint32_t id;
  const char* name;
  uint8_t crc_extra;
  uint8_t base_len;  // payload without extensions (= v1 length)
  uint8_t full_len;  // payload with all extensions
};

/// Registry lookup; nullptr for ids skyweave does not know.
[[nodiscard]] const MessageInfo* find_message(uint32_t msgid);
/// Every known message, sorted by id.
[[nodiscard]] std::span<const MessageInfo> all_messages();

/// Compile-time facts about message M (computed from M::fields()).
template <Message M>
struct MessageTraits {
  static constexpr uint8_t kCrcExtra = detail::Layout<M>::kCrcExtra;
  static constexpr uint8_t kBaseLen = static_cast<uint8_t>(detail::Layout<M>::kBaseLen);
  static constexpr uint8_t kFullLen = static_cast<uint8_t>(detail::Layout<M>::kFullLen);
};

namespace detail {
/// Writes header and checksum around a payload already at frame[10..10+full_len); truncates; returns frame size.
size_t finish_v2(uint8_t* frame, size_t full_len, const Header& h, uint32_t msgid, uint8_t crc_extra);
/// Same for v1 (payload at frame[6..6+len), never truncated).
size_t finish_v1(uint8_t* frame, size_t len, const Header& h, uint8_t msgid, uint8_t crc_extra);
}  // namespace detail

/// Encodes a MAVLink 2 frame (unsigned, zero-truncated) into `out`; returns the frame size in bytes.
template <Message M>
size_t encode(const M& msg, const Header& h, std::span<uint8_t, kMaxFrameBytes> out) {
  using L = detail::Layout<M>;
  detail::pack(msg, out.data() + kHeaderLenV2);
  return detail::finish_v2(out.data(), L::kFullLen, h, M::kId, L::kCrcExtra);
}

/// Convenience overload for tests and tools (allocates).
template <Message M>
[[nodiscard]] std::vector<uint8_t> encode(const M& msg, const Header& h) {
  std::array<uint8_t, kMaxFrameBytes> buf;
  const size_t n = encode(msg, h, std::span<uint8_t, kMaxFrameBytes>(buf));
  return std::vector<uint8_t>(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n));
}

/// Encodes a MAVLink 1 frame: base fields only, full base length. Messages with id > 255 cannot be sent as v1.
template <Message M>
size_t encode_v1(const M& msg, const Header& h, std::span<uint8_t, kMaxFrameBytes> out) {
  static_assert(M::kId <= 255, "MAVLink 1 carries only 8-bit message ids");
  using L = detail::Layout<M>;
  // pack writes the extensions too (after the base part, never interleaved), then finish_v1 overwrites past base_len.
  std::array<uint8_t, L::kFullLen> payload;
  detail::pack(msg, payload.data());
  std::copy_n(payload.data(), L::kBaseLen, out.data() + kHeaderLenV1);
  return detail::finish_v1(out.data(), L::kBaseLen, h, static_cast<uint8_t>(M::kId), L::kCrcExtra);
}

/// Decodes a payload (any length: short ones are zero-filled, extra bytes ignored).
template <Message M>
[[nodiscard]] M decode_payload(std::span<const uint8_t> payload) {
  using L = detail::Layout<M>;
  std::array<uint8_t, L::kFullLen> buf{};
  std::copy_n(payload.data(), std::min(payload.size(), L::kFullLen), buf.data());
  M msg{};
  detail::unpack(buf.data(), msg);
  return msg;
}

/// Decodes a parsed frame; nullopt if it carries a different message id.
template <Message M>
[[nodiscard]] std::optional<M> decode(const Frame& f) {
  if (f.msgid != M::kId) return std::nullopt;
  return decode_payload<M>(std::span<const uint8_t>(f.payload.data(), f.len));
}

/// Decodes `f` as whichever known message it carries and calls fn(const M&). Returns false for unknown ids.
template <class F>
bool visit(const Frame& f, F&& fn) {
  bool found = false;
  for_each_message_type([&](auto type) {
    using M = typename decltype(type)::type;
    if (!found && f.msgid == M::kId) {
      found = true;
      fn(decode_payload<M>(std::span<const uint8_t>(f.payload.data(), f.len)));
    }
  });
  return found;
}

/// One MAVLink endpoint on one link: owns sysid/compid and the per-link sequence counter (wraps at 256).
class Sender {
 public:
  Sender(uint8_t sysid, uint8_t compid) : header_{sysid, compid, 0} {}

  /// Encodes `msg` as v2 with the next sequence number and appends the frame to `out`.
  template <Message M>
  void send(const M& msg, FrameBuffer& out) {
    std::array<uint8_t, kMaxFrameBytes> buf;
    const size_t n = encode(msg, header_, std::span<uint8_t, kMaxFrameBytes>(buf));
    out.append(std::span<const uint8_t>(buf.data(), n));
    ++header_.seq;
  }

  uint8_t sysid() const { return header_.sysid; }
  uint8_t compid() const { return header_.compid; }
  /// Sequence number the next frame will carry.
  uint8_t next_seq() const { return header_.seq; }

 private:
  Header header_;
};

}  // namespace skyweave::mavlink
