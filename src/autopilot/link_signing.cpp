#include "link_signing.hpp"

#include <algorithm>
#include <span>
#include <utility>

#include "skyweave/core/assert.hpp"

namespace skyweave::autopilot {

LinkSigning::LinkSigning(const std::optional<std::array<uint8_t, 32>>& secret) {
  if (!secret) return;
  key_ = mavlink::SigningKey{*secret};
  verifier_.emplace(*key_);
}

void LinkSigning::open(int channel_id, bool require_signing) {
  SKYWEAVE_ASSERT(!require_signing || key_, "a signing channel needs CopterConfig::signing_key");
  links_.open(channel_id).require_signing = require_signing;
}

SigningStats LinkSigning::stats(int channel_id) const {
  const Link* link = links_.find(channel_id);
  return link != nullptr ? link->stats : SigningStats{};
}

void LinkSigning::advance_signing_clock(SimTime now) {
  clock_10us_ = std::max(clock_10us_, mavlink::signing_timestamp(kSimEpochUnixUs + now.micros()));
}

bool LinkSigning::accept(const Channel& ch, const mavlink::Frame& f) {
  Link* link = links_.find(ch.id);
  if (link == nullptr || !link->require_signing) return true;
  if (!f.is_signed && f.msgid == mavlink::RadioStatus::kId) return true;
  if (!link->stats.count(verifier_->verify(f, clock_10us_))) return false;
  const uint8_t link_id = f.signature[0];
  clock_10us_ = std::max(clock_10us_, verifier_->last_timestamp(f.sysid, f.compid, link_id));
  link->sign_outgoing = true;
  link->link_id = link_id;
  return true;
}

void LinkSigning::move_to_wire(Channel& ch) {
  Link* link = links_.find(ch.id);
  if (link != nullptr && link->sign_outgoing) {
    sign_into_wire(ch, *link);
  } else if (ch.wire.empty()) {
    std::swap(ch.outbox, ch.wire);  // the common case: no copy, both buffers keep their capacity
  } else {
    ch.outbox.for_each_frame([&](std::span<const uint8_t> frame) { ch.wire.append(frame); });
  }
  ch.outbox.clear();
}

void LinkSigning::sign_into_wire(Channel& ch, Link& link) {
  ch.outbox.for_each_frame([&](std::span<const uint8_t> frame) {
    std::array<uint8_t, mavlink::kMaxFrameBytes> buf{};
    std::copy(frame.begin(), frame.end(), buf.begin());
    // strictly increasing per channel, so a receiver's replay check never drops two frames of one step
    link.last_signed_10us = std::max(link.last_signed_10us + 1, clock_10us_);
    const size_t n = mavlink::sign_frame(buf, frame.size(), *key_, link.link_id, link.last_signed_10us);
    SKYWEAVE_ASSERT(n != 0, "the Copter produced a frame sign_frame cannot sign");
    ch.wire.append(std::span<const uint8_t>(buf.data(), n));
  });
}

}  // namespace skyweave::autopilot
