// FrameBuffer storage: one contiguous byte vector plus end offsets, both reused across ticks.
#include "skyweave/mavlink/frame.hpp"

#include "skyweave/core/assert.hpp"

namespace skyweave::mavlink {

void FrameBuffer::append(std::span<const uint8_t> frame) {
  SKYWEAVE_ASSERT(!frame.empty() && frame.size() <= kMaxFrameBytes, "FrameBuffer::append: not a MAVLink frame size");
  bytes_.insert(bytes_.end(), frame.begin(), frame.end());
  SKYWEAVE_ASSERT(bytes_.size() <= UINT32_MAX, "FrameBuffer: more than 4 GiB queued in one tick");
  ends_.push_back(static_cast<uint32_t>(bytes_.size()));
}

}  // namespace skyweave::mavlink
