// Streaming parser. The candidate frame is assembled in frame_.raw; raw[0] is always a magic byte while
// buffered_ > 0. needed_ == 0 means the header has not been validated yet; otherwise it is the frame's total size.
// A rejected candidate gives up only its magic byte, so a real frame hiding inside garbage is still found.
#include "skyweave/mavlink/parser.hpp"

#include <algorithm>
#include <cstring>

#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/crc.hpp"

namespace skyweave::mavlink {

namespace {
constexpr bool is_magic(uint8_t b) { return b == kMagicV2 || b == kMagicV1; }
constexpr uint8_t kKnownIncompatFlags = kIncompatFlagSigned;
}  // namespace

void Parser::reset() {
  buffered_ = 0;
  needed_ = 0;
  frame_ready_ = false;
}

size_t Parser::consume(std::span<const uint8_t> in) {
  size_t used = 0;
  uint8_t* raw = frame_.raw.data();
  while (true) {
    // no candidate: skip input up to the next magic byte
    if (buffered_ == 0) {
      const auto* begin = in.data() + used;
      const auto* end = in.data() + in.size();
      const auto* magic = std::find_if(begin, end, is_magic);
      stats_.bytes_dropped += static_cast<uint64_t>(magic - begin);
      used = static_cast<size_t>(magic - in.data());
      if (magic == end) return used;
      raw[0] = *magic;
      buffered_ = 1;
      needed_ = 0;
      ++used;
    }

    // gather the bytes needed for the next decision (header, then whole frame)
    const bool v2 = raw[0] == kMagicV2;
    const size_t header_len = v2 ? kHeaderLenV2 : kHeaderLenV1;
    const size_t target = needed_ != 0 ? needed_ : header_len;
    if (buffered_ < target) {
      const size_t take = std::min(target - buffered_, in.size() - used);
      std::memcpy(raw + buffered_, in.data() + used, take);
      buffered_ += take;
      used += take;
      if (buffered_ < target) return used;
    }

    const uint8_t len = raw[1];
    const uint32_t msgid = v2 ? (uint32_t{raw[7]} | (uint32_t{raw[8]} << 8) | (uint32_t{raw[9]} << 16)) : raw[5];
    const MessageInfo* info = find_message(msgid);

    if (needed_ == 0) {
      // header decision: unknown incompat bits and unknown ids cannot be checked, so they are not frames to us
      if (v2 && (raw[2] & ~kKnownIncompatFlags) != 0) {
        ++stats_.bad_incompat_flags;
        resync();
        continue;
      }
      if (info == nullptr) {
        ++stats_.unknown_msgid;
        resync();
        continue;
      }
      const bool is_signed = v2 && (raw[2] & kIncompatFlagSigned) != 0;
      needed_ = header_len + len + kChecksumLen + (is_signed ? kSignatureLen : 0);
      continue;
    }

    // whole frame: verify the checksum
    uint16_t crc = crc_accumulate(std::span<const uint8_t>(raw + 1, header_len - 1 + len), kCrcInit);
    crc = crc_accumulate(info->crc_extra, crc);
    const size_t ck = header_len + len;
    if (raw[ck] != static_cast<uint8_t>(crc & 0xFF) || raw[ck + 1] != static_cast<uint8_t>(crc >> 8)) {
      ++stats_.crc_errors;
      resync();
      continue;
    }

    // deliver
    Frame& f = frame_;
    f.version = v2 ? 2 : 1;
    f.len = len;
    f.incompat_flags = v2 ? raw[2] : 0;
    f.compat_flags = v2 ? raw[3] : 0;
    f.seq = v2 ? raw[4] : raw[2];
    f.sysid = v2 ? raw[5] : raw[3];
    f.compid = v2 ? raw[6] : raw[4];
    f.msgid = msgid;
    std::memcpy(f.payload.data(), raw + header_len, len);
    std::memset(f.payload.data() + len, 0, f.payload.size() - len);
    f.is_signed = v2 && (raw[2] & kIncompatFlagSigned) != 0;
    if (f.is_signed) {
      std::memcpy(f.signature.data(), raw + ck + kChecksumLen, kSignatureLen);
    } else {
      f.signature.fill(0);
    }
    f.raw_len = needed_;
    ++stats_.frames_ok;
    frame_ready_ = true;
    return used;
  }
}

void Parser::resync() {
  // give up the magic byte of the failed candidate, then restart at the next magic byte already buffered
  uint8_t* raw = frame_.raw.data();
  const auto* magic = std::find_if(raw + 1, raw + buffered_, is_magic);
  const size_t skip = static_cast<size_t>(magic - raw);
  stats_.bytes_dropped += skip;
  std::memmove(raw, raw + skip, buffered_ - skip);
  buffered_ -= skip;
  needed_ = 0;
}

void Parser::release_frame() {
  // bytes buffered beyond the delivered frame (only after a resync) are rescanned from their first magic byte
  uint8_t* raw = frame_.raw.data();
  const size_t total = frame_.raw_len;
  const auto* magic = std::find_if(raw + total, raw + buffered_, is_magic);
  const size_t skip = static_cast<size_t>(magic - raw);
  stats_.bytes_dropped += skip - total;
  std::memmove(raw, raw + skip, buffered_ - skip);
  buffered_ -= skip;
  needed_ = 0;
  frame_ready_ = false;
}

std::optional<Frame> parse_frame(std::span<const uint8_t> bytes) {
  if (bytes.size() > kMaxFrameBytes) return std::nullopt;
  Parser parser;
  std::optional<Frame> out;
  size_t count = 0;
  parser.feed(bytes, [&](const Frame& f) {
    if (count++ == 0) out = f;
  });
  if (count != 1 || out->raw_len != bytes.size()) return std::nullopt;
  return out;
}

}  // namespace skyweave::mavlink
