#include "fc_signing.hpp"

#include <algorithm>

#include "skyweave/mavlink/messages.hpp"

namespace skyweave::companion {

FcSigning::FcSigning(const mavlink::SigningKey& key, uint8_t link_id) : key_(key), verifier_(key), link_id_(link_id) {}

std::span<const uint8_t> FcSigning::sign(std::span<const uint8_t> frame, uint64_t unix_us) {
  if (frame.size() > buf_.size()) return {};
  clock_10us_ = std::max(clock_10us_, mavlink::signing_timestamp(unix_us));
  const uint64_t stamp = std::max(last_signed_10us_ + 1, clock_10us_);
  std::copy(frame.begin(), frame.end(), buf_.begin());
  const size_t n = mavlink::sign_frame(buf_, frame.size(), key_, link_id_, stamp);
  if (n == 0) return {};
  last_signed_10us_ = stamp;
  ++stats_.signed_sent;
  return {buf_.data(), n};
}

bool FcSigning::accept(const mavlink::Frame& f, uint64_t unix_us) {
  if (!f.is_signed && f.msgid == mavlink::RadioStatus::kId) return true;
  clock_10us_ = std::max(clock_10us_, mavlink::signing_timestamp(unix_us));
  if (!stats_.count(verifier_.verify(f, clock_10us_))) return false;
  clock_10us_ = std::max(clock_10us_, verifier_.last_timestamp(f.sysid, f.compid, f.signature[0]));
  return true;
}

}  // namespace skyweave::companion
