#pragma once
// MAVLink 2 signing on the Copter's links, as ArduPilot does it with a key loaded (MAVLink 2 message signing spec).
// Incoming: on a channel that requires signing, only frames with a valid signature and a fresh timestamp reach the
// protocol services; RADIO_STATUS is also accepted unsigned (ArduPilot's accept_unsigned_callback). One replay
// table serves all channels, so a frame captured on one link cannot be replayed on another.
// Outgoing: after the first valid signed frame, the channel signs everything with that frame's link id.
// The vehicle's signing clock is simulated time (kSimEpochUnixUs + now) raised to the newest accepted incoming
// timestamp, like the C library's signing->timestamp: a ground station that signs with its wall clock (ahead of the
// simulated 2026-01-01 epoch) then accepts our replies instead of finding them a minute too old.
#include <array>
#include <cstdint>
#include <optional>

#include "channel.hpp"
#include "skyweave/autopilot/copter.hpp"
#include "skyweave/mavlink/signing.hpp"

namespace skyweave::autopilot {

class LinkSigning {
 public:
  explicit LinkSigning(const std::optional<std::array<uint8_t, 32>>& secret);
  LinkSigning(const LinkSigning&) = delete;
  LinkSigning& operator=(const LinkSigning&) = delete;

  bool has_key() const { return key_.has_value(); }
  /// require_signing needs a key (asserts).
  void open(int channel_id, bool require_signing);
  void close(int channel_id) { links_.close(channel_id); }
  /// Counters of a channel (zeros for unknown ids and channels that do not sign).
  SigningStats stats(int channel_id) const;
  /// Raises the signing clock to simulated time `now` (once per step, before frames are checked). Inline: most
  /// vehicles have no key.
  void advance_clock(SimTime now) {
    if (key_) advance_signing_clock(now);
  }
  /// On a signing channel: checks `f` and counts it; false = drop. Always true elsewhere.
  bool accept(const Channel& ch, const mavlink::Frame& f);
  /// Moves this step's frames from ch.outbox to ch.wire, signing them once the channel signs. Inline: most loops
  /// the outbox is empty.
  void flush(Channel& ch) {
    if (!ch.outbox.empty()) move_to_wire(ch);
  }

 private:
  struct Link {
    bool require_signing = false;
    bool sign_outgoing = false;     // set by the first validly signed frame received
    uint8_t link_id = 0;            // link id of the newest validly signed frame received
    uint64_t last_signed_10us = 0;  // timestamp of the last frame we signed (strictly increasing)
    SigningStats stats;
  };
  void advance_signing_clock(SimTime now);
  void move_to_wire(Channel& ch);
  void sign_into_wire(Channel& ch, Link& link);

  PerChannel<Link> links_;
  // one replay table and one clock for the whole vehicle, as in the MAVLink C library ArduPilot uses
  std::optional<mavlink::SigningKey> key_;
  std::optional<mavlink::SignatureVerifier> verifier_;
  uint64_t clock_10us_ = 0;  // max(simulated time, newest accepted incoming timestamp)
};

}  // namespace skyweave::autopilot
