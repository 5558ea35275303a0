#pragma once
// MAVLink 2 signing on the companion computer's link to a real flight controller that has a signing key loaded
// (ArduPilot: MAVLink "Message Signing", set up from a ground station with SETUP_SIGNING; PX4 the same). Such a
// vehicle drops unsigned commands on every link, so `skyweave agent --signing-key` signs everything it sends and,
// in turn, passes on to the MCU only frames that carry a valid, fresh signature (RADIO_STATUS excepted, as ArduPilot
// accepts it unsigned from radios). Timestamps are the companion's real clock (10 µs since 2015, as the MAVLink
// spec asks of a system with a wall clock), raised to the newest accepted incoming timestamp like the C library.
#include <array>
#include <cstdint>
#include <span>

#include "skyweave/mavlink/frame.hpp"
#include "skyweave/mavlink/signing.hpp"

namespace skyweave::companion {

struct FcSigningStats : mavlink::SignatureCounts {  // frames from the flight controller, by outcome
  uint64_t signed_sent = 0;
};

class FcSigning {
 public:
  /// `link_id` goes into every signature this side sends (MAVLink: the sender's channel).
  FcSigning(const mavlink::SigningKey& key, uint8_t link_id);

  /// `frame` (one unsigned MAVLink 2 frame) signed at `unix_us`; timestamps strictly increase, so the flight
  /// controller's replay check never drops two frames sent in the same microsecond. Empty when the bytes are not a
  /// frame that can be signed (MAVLink 1, already signed, unknown message): those are not sent.
  std::span<const uint8_t> sign(std::span<const uint8_t> frame, uint64_t unix_us);

  /// True when an incoming frame may reach the MCU; counts the others by reason.
  bool accept(const mavlink::Frame& frame, uint64_t unix_us);

  const FcSigningStats& stats() const { return stats_; }

 private:
  mavlink::SigningKey key_;
  mavlink::SignatureVerifier verifier_;
  uint8_t link_id_;
  uint64_t clock_10us_ = 0;        // newest of real time and accepted incoming timestamps
  uint64_t last_signed_10us_ = 0;  // newest timestamp this side sent
  std::array<uint8_t, mavlink::kMaxFrameBytes> buf_{};
  FcSigningStats stats_;
};

}  // namespace skyweave::companion
