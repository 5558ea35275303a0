#pragma once
// Streaming MAVLink v1/v2 parser for one link direction. Holds one fixed frame-sized buffer, never allocates,
// never reads past its input, and resynchronises after garbage: a candidate frame that fails (bad CRC, unknown
// msgid, unknown incompat flag) costs only its magic byte, and scanning restarts at the byte after it.
#include <cstdint>
#include <optional>
#include <span>

#include "skyweave/mavlink/frame.hpp"

namespace skyweave::mavlink {

struct MessageInfo;  // codec.hpp

class Parser {
 public:
  struct Stats {
    uint64_t frames_ok = 0;           // delivered frames
    uint64_t crc_errors = 0;          // known msgid, checksum mismatch
    uint64_t unknown_msgid = 0;       // CRC cannot be checked: skipped, not delivered
    uint64_t bytes_dropped = 0;       // bytes not part of any delivered frame
    uint64_t bad_incompat_flags = 0;  // v2 header with an incompat bit we do not understand
  };

  /// Feeds received bytes; calls on_frame(const Frame&) for each complete valid frame, in order. The Frame reference
  /// is valid only during the call. Frames may span several feed() calls. on_frame must not call feed() re-entrantly.
  template <class F>
  void feed(std::span<const uint8_t> bytes, F&& on_frame) {
    while (true) {
      bytes = bytes.subspan(consume(bytes));
      if (!frame_ready_) return;
      on_frame(static_cast<const Frame&>(frame_));
      release_frame();
    }
  }

  const Stats& stats() const { return stats_; }
  /// Bytes of an incomplete candidate frame currently held.
  size_t buffered() const { return buffered_; }
  /// Discards any partial frame (e.g. when a link is reset); stats are kept.
  void reset();

 private:
  enum class Decision { NeedMore, Reject, Frame };
  // Consumes input until a frame is ready (frame_ready_) or all input is used; returns the bytes consumed.
  size_t consume(std::span<const uint8_t> in);
  // Skips input to the next magic byte and starts a candidate there; false when the input ran out first.
  bool start_candidate(std::span<const uint8_t> in, size_t& used);
  // Buffers the bytes the next decision needs (header, then whole frame); false when the input ran out first.
  bool gather(std::span<const uint8_t> in, size_t& used);
  // The buffered candidate's header (needed_ == 0) or whole frame (checksum) judged.
  Decision decide();
  Decision check_header(const MessageInfo* info);
  Decision check_checksum(const MessageInfo& info);
  // Fills frame_ from the verified candidate.
  void deliver();
  bool is_v2() const { return frame_.raw[0] == kMagicV2; }
  size_t header_len() const;
  uint32_t candidate_msgid() const;
  bool candidate_signed() const;
  // Drops the buffered magic byte and moves the buffer to the next magic byte, if any.
  void resync();
  void release_frame();

  Frame frame_;           // frame_.raw doubles as the assembly buffer
  size_t buffered_ = 0;   // bytes held in frame_.raw
  size_t needed_ = 0;     // bytes the current candidate needs before the next decision
  const MessageInfo* info_ = nullptr;  // the candidate's message, once its header passed (needed_ != 0)
  bool frame_ready_ = false;
  Stats stats_;
};

/// Parses exactly one complete frame (as produced by encode or found in a FrameBuffer/tlog). nullopt if the bytes are
/// not exactly one valid frame of a known message.
[[nodiscard]] std::optional<Frame> parse_frame(std::span<const uint8_t> bytes);

/// True when `bytes` hold at least one complete valid frame of a known message anywhere (e.g. a UDP datagram from a
/// flight controller, which may pack several).
[[nodiscard]] bool holds_frame(std::span<const uint8_t> bytes);

}  // namespace skyweave::mavlink
