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
  while (true) {
    if (buffered_ == 0 && !start_candidate(in, used)) return used;
    if (!gather(in, used)) return used;
    switch (decide()) {
      case Decision::NeedMore: continue;
      case Decision::Reject: resync(); continue;
      case Decision::Frame:
        deliver();
        return used;
    }
  }
}

bool Parser::start_candidate(std::span<const uint8_t> in, size_t& used) {
  // no candidate: skip input up to the next magic byte
  const auto* begin = in.data() + used;
  const auto* end = in.data() + in.size();
  const auto* magic = std::find_if(begin, end, is_magic);
  stats_.bytes_dropped += static_cast<uint64_t>(magic - begin);
  used = static_cast<size_t>(magic - in.data());
  if (magic == end) return false;
  frame_.raw[0] = *magic;
  buffered_ = 1;
  needed_ = 0;
  ++used;
  return true;
}

bool Parser::gather(std::span<const uint8_t> in, size_t& used) {
  // the bytes needed for the next decision: the header first, then the whole frame
  const size_t target = needed_ != 0 ? needed_ : header_len();
  if (buffered_ >= target) return true;
  const size_t take = std::min(target - buffered_, in.size() - used);
  std::memcpy(frame_.raw.data() + buffered_, in.data() + used, take);
  buffered_ += take;
  used += take;
  return buffered_ >= target;
}

size_t Parser::header_len() const { return is_v2() ? kHeaderLenV2 : kHeaderLenV1; }

uint32_t Parser::candidate_msgid() const {
  const uint8_t* raw = frame_.raw.data();
  return is_v2() ? (uint32_t{raw[7]} | (uint32_t{raw[8]} << 8) | (uint32_t{raw[9]} << 16)) : raw[5];
}

bool Parser::candidate_signed() const { return is_v2() && (frame_.raw[2] & kIncompatFlagSigned) != 0; }

Parser::Decision Parser::decide() {
  // the header's look-up is kept for the checksum, so a frame costs one registry search
  if (needed_ == 0) return check_header(find_message(candidate_msgid()));
  return check_checksum(*info_);
}

Parser::Decision Parser::check_header(const MessageInfo* info) {
  // unknown incompat bits and unknown ids cannot be checked, so they are not frames to us
  if (is_v2() && (frame_.raw[2] & ~kKnownIncompatFlags) != 0) {
    ++stats_.bad_incompat_flags;
    return Decision::Reject;
  }
  if (info == nullptr) {
    ++stats_.unknown_msgid;
    return Decision::Reject;
  }
  needed_ = header_len() + frame_.raw[1] + kChecksumLen + (candidate_signed() ? kSignatureLen : 0);
  info_ = info;
  return Decision::NeedMore;
}

Parser::Decision Parser::check_checksum(const MessageInfo& info) {
  const uint8_t* raw = frame_.raw.data();
  const size_t len = raw[1];
  uint16_t crc = crc_accumulate(std::span<const uint8_t>(raw + 1, header_len() - 1 + len), kCrcInit);
  crc = crc_accumulate(info.crc_extra, crc);
  const size_t ck = header_len() + len;
  if (raw[ck] == static_cast<uint8_t>(crc & 0xFF) && raw[ck + 1] == static_cast<uint8_t>(crc >> 8))
    return Decision::Frame;
  ++stats_.crc_errors;
  return Decision::Reject;
}

void Parser::deliver() {
  const uint8_t* raw = frame_.raw.data();
  const bool v2 = is_v2();
  const size_t hl = header_len();
  Frame& f = frame_;
  f.version = v2 ? 2 : 1;
  f.len = raw[1];
  f.incompat_flags = v2 ? raw[2] : 0;
  f.compat_flags = v2 ? raw[3] : 0;
  f.seq = v2 ? raw[4] : raw[2];
  f.sysid = v2 ? raw[5] : raw[3];
  f.compid = v2 ? raw[6] : raw[4];
  f.msgid = candidate_msgid();
  std::memcpy(f.payload.data(), raw + hl, f.len);
  std::memset(f.payload.data() + f.len, 0, f.payload.size() - f.len);
  f.is_signed = candidate_signed();
  if (f.is_signed) {
    std::memcpy(f.signature.data(), raw + hl + f.len + kChecksumLen, kSignatureLen);
  } else {
    f.signature.fill(0);
  }
  f.raw_len = needed_;
  ++stats_.frames_ok;
  frame_ready_ = true;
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

bool holds_frame(std::span<const uint8_t> bytes) {
  Parser parser;
  bool found = false;
  parser.feed(bytes, [&](const Frame&) { found = true; });
  return found;
}

}  // namespace skyweave::mavlink
