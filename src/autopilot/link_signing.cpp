// MAVLink 2 signing on the Copter's links (MAVLink "Message Signing"), as ArduPilot does it with a key loaded
// (libraries/GCS_MAVLink/GCS_Signing.cpp).
// Incoming: on a channel that requires signing, only frames with a valid signature and a fresh timestamp reach the
// protocol code; RADIO_STATUS is also accepted unsigned (ArduPilot's accept_unsigned_callback). One replay table
// serves all channels, so a frame captured on one link cannot be replayed on another.
// Outgoing: after the first valid signed frame, the channel signs everything with that frame's link id.
// The vehicle's signing clock is simulated time (kSimEpochUnixUs + now, from step()) raised to the newest accepted
// incoming timestamp, like the C library's signing->timestamp: a ground station that signs with its wall clock
// (ahead of the simulated 2026-01-01 epoch) then accepts our replies instead of finding them a minute too old.
#include <algorithm>
#include <array>
#include <span>
#include <utility>

#include "copter_impl.hpp"
#include "skyweave/core/assert.hpp"

namespace skyweave::autopilot {

bool Copter::Impl::accept_signed(Channel& ch, const mavlink::Frame& f) {
  if (!ch.require_signing) return true;
  if (!f.is_signed && f.msgid == mavlink::RadioStatus::kId) return true;
  switch (verifier->verify(f, signing_clock_10us)) {
    case mavlink::VerifyResult::Ok: break;
    case mavlink::VerifyResult::NotSigned: ++ch.signing.unsigned_dropped; return false;
    case mavlink::VerifyResult::BadSignature: ++ch.signing.bad_signature; return false;
    case mavlink::VerifyResult::Replayed: ++ch.signing.replayed; return false;
    case mavlink::VerifyResult::TooOld: ++ch.signing.too_old; return false;
  }
  ++ch.signing.accepted;
  const uint8_t link_id = f.signature[0];
  signing_clock_10us = std::max(signing_clock_10us, verifier->last_timestamp(f.sysid, f.compid, link_id));
  ch.sign_outgoing = true;
  ch.sign_link_id = link_id;
  return true;
}

void Copter::Impl::flush_outbox(Channel& ch) {
  if (ch.outbox.empty()) return;
  if (!ch.sign_outgoing) {
    if (ch.wire.empty()) {
      std::swap(ch.outbox, ch.wire);  // the common case: no copy, both buffers keep their capacity
    } else {
      ch.outbox.for_each_frame([&](std::span<const uint8_t> frame) { ch.wire.append(frame); });
      ch.outbox.clear();
    }
    return;
  }
  ch.outbox.for_each_frame([&](std::span<const uint8_t> frame) {
    std::array<uint8_t, mavlink::kMaxFrameBytes> buf{};
    std::copy(frame.begin(), frame.end(), buf.begin());
    // strictly increasing per channel, so a receiver's replay check never drops two frames of one step
    ch.sign_last_10us = std::max(ch.sign_last_10us + 1, signing_clock_10us);
    const size_t n = mavlink::sign_frame(buf, frame.size(), *signing_key, ch.sign_link_id, ch.sign_last_10us);
    SKYWEAVE_ASSERT(n != 0, "the Copter produced a frame sign_frame cannot sign");
    ch.wire.append(std::span<const uint8_t>(buf.data(), n));
  });
  ch.outbox.clear();
}

}  // namespace skyweave::autopilot
