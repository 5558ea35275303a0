#include "channel.hpp"

#include <algorithm>

namespace skyweave::autopilot {

void ChannelSet::close(int id) {
  channels_.erase(std::remove_if(channels_.begin(), channels_.end(), [id](const auto& c) { return c->id == id; }),
                  channels_.end());
}

bool ChannelSet::no_frames_pending() const {
  return std::all_of(channels_.begin(), channels_.end(), [](const auto& c) { return c->outbox.empty(); });
}

Channel* ChannelSet::find(int id) {
  for (auto& ch : channels_) {
    if (ch->id == id) return ch.get();
  }
  return nullptr;
}

}  // namespace skyweave::autopilot
