// The message registry: one MessageInfo per type in AllMessages, built at compile time, looked up by binary search.
#include <algorithm>
#include <array>

#include "skyweave/mavlink/codec.hpp"

namespace skyweave::mavlink {

namespace {

constexpr std::array<MessageInfo, kMessageCount> make_registry() {
  std::array<MessageInfo, kMessageCount> table{};
  size_t i = 0;
  for_each_message_type([&](auto type) {
    using M = typename decltype(type)::type;
    table[i++] = MessageInfo{M::kId, M::kName, MessageTraits<M>::kCrcExtra, MessageTraits<M>::kBaseLen,
                             MessageTraits<M>::kFullLen};
  });
  return table;
}

constexpr std::array<MessageInfo, kMessageCount> kRegistry = make_registry();

constexpr bool sorted_unique_ids() {
  for (size_t i = 1; i < kRegistry.size(); ++i) {
    if (kRegistry[i - 1].id >= kRegistry[i].id) return false;
  }
  return true;
}
static_assert(sorted_unique_ids(), "AllMessages must be sorted by id without duplicates");

// Message ids below 256 (all of common.xml's frequent ones) index their registry slot directly: every parsed frame
// looks its id up, and the binary search cost ~90 instructions. -1 = no such message.
constexpr size_t kDirectIds = 256;
constexpr std::array<int16_t, kDirectIds> make_direct_index() {
  std::array<int16_t, kDirectIds> index{};
  index.fill(-1);
  for (size_t i = 0; i < kRegistry.size() && kRegistry[i].id < kDirectIds; ++i) {
    index[kRegistry[i].id] = static_cast<int16_t>(i);
  }
  return index;
}
constexpr std::array<int16_t, kDirectIds> kDirectIndex = make_direct_index();
static_assert(kMessageCount < 32768, "registry slots must fit the direct index's int16_t");

}  // namespace

const MessageInfo* find_message(uint32_t msgid) {
  if (msgid < kDirectIds) {
    const int16_t slot = kDirectIndex[msgid];
    return slot < 0 ? nullptr : &kRegistry[static_cast<size_t>(slot)];
  }
  const auto it = std::lower_bound(kRegistry.begin(), kRegistry.end(), msgid,
                                   [](const MessageInfo& m, uint32_t id) { return m.id < id; });
  return (it != kRegistry.end() && it->id == msgid) ? &*it : nullptr;
}

std::span<const MessageInfo> all_messages() { return kRegistry; }

}  // namespace skyweave::mavlink
