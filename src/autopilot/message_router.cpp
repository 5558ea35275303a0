#include "message_router.hpp"

#include <utility>

#include "skyweave/core/assert.hpp"

namespace skyweave::autopilot {

void MessageRouter::add(uint32_t msgid, Handler handler) {
  const bool inserted = handlers_.emplace(msgid, std::move(handler)).second;
  SKYWEAVE_ASSERT(inserted, "two services registered the same MAVLink message");
}

bool MessageRouter::dispatch(Channel& ch, const mavlink::Frame& f) const {
  const auto it = handlers_.find(f.msgid);
  if (it == handlers_.end()) return false;
  it->second(ch, f);
  return true;
}

}  // namespace skyweave::autopilot
