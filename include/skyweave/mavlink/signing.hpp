#pragma once
// MAVLink 2 message signing (MAVLink developer guide, "Message Signing"). signature = first 6 bytes of
// SHA-256(secret_key ‖ header (10 bytes, magic included) ‖ payload ‖ checksum ‖ link_id ‖ timestamp).
// Timestamps are in 10 µs units since 2015-01-01 UTC and, in skyweave, come from simulated time.
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <string_view>

#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/frame.hpp"

namespace skyweave::mavlink {

struct SigningKey {
  std::array<uint8_t, 32> secret{};
};

/// Unix time of the signing epoch (2015-01-01 00:00:00 UTC), seconds.
inline constexpr uint64_t kSigningEpochUnixS = 1420070400;
/// Replay window: a frame more than this far behind the receiver's clock is rejected (1 minute, 10 µs units).
inline constexpr uint64_t kSigningMaxAge10us = 6000000;

/// Converts Unix microseconds to signing timestamp units (10 µs since the signing epoch); 0 before the epoch.
constexpr uint64_t signing_timestamp(uint64_t unix_us) {
  constexpr uint64_t epoch_us = kSigningEpochUnixS * 1000000;
  return unix_us <= epoch_us ? 0 : (unix_us - epoch_us) / 10;
}

/// The 6-byte signature over `signed_part` = a signed frame's bytes up to and including the timestamp
/// (i.e. everything except the last 6 bytes).
[[nodiscard]] std::array<uint8_t, 6> compute_signature(const SigningKey& key, std::span<const uint8_t> signed_part);

/// Signs an unsigned v2 frame held in `frame[0..len)`: sets the signed incompat flag, recomputes the checksum
/// (which covers that flag) and appends link_id, timestamp (48 bit) and signature. Returns the new length, or 0 if
/// the bytes are not an unsigned v2 frame of a known message.
size_t sign_frame(std::span<uint8_t, kMaxFrameBytes> frame, size_t len, const SigningKey& key, uint8_t link_id,
                  uint64_t timestamp_10us);

/// encode() followed by sign_frame().
template <Message M>
size_t encode_signed(const M& msg, const Header& h, const SigningKey& key, uint8_t link_id, uint64_t timestamp_10us,
                     std::span<uint8_t, kMaxFrameBytes> out) {
  return sign_frame(out, encode(msg, h, out), key, link_id, timestamp_10us);
}

enum class VerifyResult : uint8_t { Ok, NotSigned, BadSignature, Replayed, TooOld };
std::string_view to_string(VerifyResult r);

/// What a receiver made of the frames it verified, by outcome (a vehicle's link, a companion's link to its FC).
struct SignatureCounts {
  uint64_t accepted = 0;          // validly signed frames handled
  uint64_t unsigned_dropped = 0;  // unsigned frames (v1 or v2) dropped
  uint64_t bad_signature = 0;
  uint64_t replayed = 0;          // timestamp not newer than the last one of that (sysid, compid, link id)
  uint64_t too_old = 0;           // timestamp more than a minute behind the receiver's signing clock
  uint64_t dropped() const { return unsigned_dropped + bad_signature + replayed + too_old; }
  /// Counts `r`; true when the frame is accepted (VerifyResult::Ok).
  bool count(VerifyResult r) {
    switch (r) {
      case VerifyResult::Ok: ++accepted; return true;
      case VerifyResult::NotSigned: ++unsigned_dropped; return false;
      case VerifyResult::BadSignature: ++bad_signature; return false;
      case VerifyResult::Replayed: ++replayed; return false;
      case VerifyResult::TooOld: ++too_old; return false;
    }
    return false;
  }
};

/// Receiver side: checks signatures and the replay rule. Keeps the newest accepted timestamp per
/// (sysid, compid, link_id); a frame must be newer than that and not more than kSigningMaxAge10us behind local time.
class SignatureVerifier {
 public:
  explicit SignatureVerifier(const SigningKey& key) : key_(key) {}

  /// `local_timestamp_10us` is the receiver's current time in signing units (from sim time). On Ok the stream's
  /// timestamp advances; on any rejection state is unchanged.
  [[nodiscard]] VerifyResult verify(const Frame& frame, uint64_t local_timestamp_10us);

  /// Newest accepted timestamp of a stream, 0 if none.
  uint64_t last_timestamp(uint8_t sysid, uint8_t compid, uint8_t link_id) const;

 private:
  static uint32_t stream_key(uint8_t sysid, uint8_t compid, uint8_t link_id) {
    return (uint32_t{sysid} << 16) | (uint32_t{compid} << 8) | link_id;
  }
  SigningKey key_;
  std::map<uint32_t, uint64_t> last_;  // ordered map: deterministic iteration if ever dumped
};

}  // namespace skyweave::mavlink
