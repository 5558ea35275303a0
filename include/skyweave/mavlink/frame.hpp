#pragma once
// One MAVLink frame as parsed off the wire, and FrameBuffer, the per-tick queue of complete frames for one link
// direction. Frames are plain bytes (v1 or v2, optionally signed); see codec.hpp to build them, parser.hpp to read them.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace skyweave::mavlink {

/// Largest possible frame: 10-byte v2 header + 255 payload + 2 checksum + 13 signature.
inline constexpr size_t kMaxFrameBytes = 280;
inline constexpr uint8_t kMagicV1 = 0xFE;
inline constexpr uint8_t kMagicV2 = 0xFD;
inline constexpr uint8_t kIncompatFlagSigned = 0x01;
inline constexpr size_t kHeaderLenV1 = 6;   // magic len seq sysid compid msgid
inline constexpr size_t kHeaderLenV2 = 10;  // magic len incompat compat seq sysid compid msgid[3]
inline constexpr size_t kChecksumLen = 2;
inline constexpr size_t kSignatureLen = 13;  // link_id, 6-byte timestamp, 6-byte signature

/// One parsed frame. Invariant (kept by Parser and parse_frame): payload bytes at index >= len are zero.
struct Frame {
  uint8_t version = 2;  // 1 or 2
  uint8_t len = 0;
  uint8_t incompat_flags = 0;  // always 0 for v1
  uint8_t compat_flags = 0;    // always 0 for v1
  uint8_t seq = 0;
  uint8_t sysid = 0;
  uint8_t compid = 0;
  uint32_t msgid = 0;
  std::array<uint8_t, 255> payload{};
  bool is_signed = false;
  std::array<uint8_t, 13> signature{};  // link_id, timestamp (6, LE), signature (6) when is_signed
  std::array<uint8_t, kMaxFrameBytes> raw{};  // the complete frame as on the wire
  size_t raw_len = 0;

  /// The complete wire bytes (magic through checksum, plus signature when signed).
  std::span<const uint8_t> bytes() const { return {raw.data(), raw_len}; }
};

/// Complete frames queued for one link direction during a tick. Appending is amortised allocation-free:
/// clear() keeps the capacity, so a buffer reused every tick stops allocating after warm-up.
class FrameBuffer {
 public:
  /// Appends one complete frame (its bytes are copied).
  void append(std::span<const uint8_t> frame);
  /// All queued frames back to back, in append order.
  std::span<const uint8_t> bytes() const { return {bytes_.data(), bytes_.size()}; }
  size_t frame_count() const { return ends_.size(); }
  bool empty() const { return ends_.empty(); }
  /// Calls f(std::span<const uint8_t>) for each frame in append order.
  template <class F>
  void for_each_frame(F&& f) const {
    size_t begin = 0;
    for (uint32_t end : ends_) {
      f(std::span<const uint8_t>(bytes_.data() + begin, end - begin));
      begin = end;
    }
  }
  void clear() {
    bytes_.clear();
    ends_.clear();
  }

 private:
  std::vector<uint8_t> bytes_;
  std::vector<uint32_t> ends_;  // end offset of each frame in bytes_
};

}  // namespace skyweave::mavlink
