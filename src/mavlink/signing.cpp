// MAVLink 2 signing. Hashed bytes, confirmed against the reference C library (mavlink_sign_packet is given the
// frame from its magic byte: the 10-byte header includes 0xFD) and pymavlink: key ‖ header ‖ payload ‖ checksum ‖
// link_id ‖ 48-bit little-endian timestamp; the signature is the first 6 bytes of the SHA-256 digest.
#include "skyweave/mavlink/signing.hpp"

#include <algorithm>

#include "skyweave/mavlink/crc.hpp"
#include "skyweave/mavlink/sha256.hpp"

namespace skyweave::mavlink {

namespace {
constexpr size_t kTimestampOffset = 1;  // within the 13-byte signature block
constexpr size_t kSignatureOffset = 7;
constexpr size_t kSignatureBytes = 6;

uint64_t read_timestamp(const uint8_t* p) {
  uint64_t t = 0;
  for (size_t i = 0; i < 6; ++i) t |= uint64_t{p[i]} << (8 * i);
  return t;
}
}  // namespace

std::array<uint8_t, 6> compute_signature(const SigningKey& key, std::span<const uint8_t> signed_part) {
  Sha256 sha;
  sha.update(key.secret);
  sha.update(signed_part);
  const Sha256::Digest digest = sha.finish();
  std::array<uint8_t, 6> out;
  std::copy_n(digest.begin(), out.size(), out.begin());
  return out;
}

size_t sign_frame(std::span<uint8_t, kMaxFrameBytes> frame, size_t len, const SigningKey& key, uint8_t link_id,
                  uint64_t timestamp_10us) {
  uint8_t* p = frame.data();
  if (len < kHeaderLenV2 + kChecksumLen || p[0] != kMagicV2 || (p[2] & kIncompatFlagSigned) != 0) return 0;
  const size_t payload_len = p[1];
  if (len != kHeaderLenV2 + payload_len + kChecksumLen) return 0;
  const uint32_t msgid = uint32_t{p[7]} | (uint32_t{p[8]} << 8) | (uint32_t{p[9]} << 16);
  const MessageInfo* info = find_message(msgid);
  if (info == nullptr) return 0;

  // the incompat flags are covered by the checksum, so it must be recomputed after setting the signed bit
  p[2] = static_cast<uint8_t>(p[2] | kIncompatFlagSigned);
  const size_t ck = kHeaderLenV2 + payload_len;
  uint16_t crc = crc_accumulate(std::span<const uint8_t>(p + 1, ck - 1), kCrcInit);
  crc = crc_accumulate(info->crc_extra, crc);
  p[ck] = static_cast<uint8_t>(crc & 0xFF);
  p[ck + 1] = static_cast<uint8_t>(crc >> 8);

  // link id, 48-bit little-endian timestamp, then the signature over everything before it
  uint8_t* block = p + ck + kChecksumLen;
  block[0] = link_id;
  for (size_t i = 0; i < 6; ++i) block[kTimestampOffset + i] = static_cast<uint8_t>(timestamp_10us >> (8 * i));
  const size_t signed_len = ck + kChecksumLen + kSignatureOffset;
  const auto sig = compute_signature(key, std::span<const uint8_t>(p, signed_len));
  std::copy(sig.begin(), sig.end(), block + kSignatureOffset);
  return signed_len + kSignatureBytes;
}

std::string_view to_string(VerifyResult r) {
  switch (r) {
    case VerifyResult::Ok: return "Ok";
    case VerifyResult::NotSigned: return "NotSigned";
    case VerifyResult::BadSignature: return "BadSignature";
    case VerifyResult::Replayed: return "Replayed";
    case VerifyResult::TooOld: return "TooOld";
  }
  return "unknown";
}

VerifyResult SignatureVerifier::verify(const Frame& frame, uint64_t local_timestamp_10us) {
  // only a consistent signed v2 frame (e.g. from Parser) is checked; anything else is "not signed"
  if (frame.version != 2 || !frame.is_signed || frame.raw_len > kMaxFrameBytes ||
      frame.raw_len != kHeaderLenV2 + size_t{frame.len} + kChecksumLen + kSignatureLen) {
    return VerifyResult::NotSigned;
  }
  const size_t signed_len = frame.raw_len - kSignatureBytes;
  const auto expected = compute_signature(key_, std::span<const uint8_t>(frame.raw.data(), signed_len));
  if (!std::equal(expected.begin(), expected.end(), frame.raw.data() + signed_len)) return VerifyResult::BadSignature;

  const uint8_t link_id = frame.signature[0];
  const uint64_t ts = read_timestamp(frame.signature.data() + kTimestampOffset);
  const uint32_t key = stream_key(frame.sysid, frame.compid, link_id);
  const auto it = last_.find(key);
  if (it != last_.end() && ts <= it->second) return VerifyResult::Replayed;
  if (ts + kSigningMaxAge10us < local_timestamp_10us) return VerifyResult::TooOld;
  last_[key] = ts;
  return VerifyResult::Ok;
}

uint64_t SignatureVerifier::last_timestamp(uint8_t sysid, uint8_t compid, uint8_t link_id) const {
  const auto it = last_.find(stream_key(sysid, compid, link_id));
  return it == last_.end() ? 0 : it->second;
}

}  // namespace skyweave::mavlink
