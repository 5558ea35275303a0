#include "skyweave/companion/peer_table.hpp"

#include <arpa/inet.h>

#include <charconv>

#include "skyweave/core/settings.hpp"

namespace skyweave::companion {
namespace {

[[noreturn]] void bad_peer(const std::string& text, const std::string& why) {
  throw ConfigError("--peer '" + text + "': " + why + "; expected ID=ADDR:PORT, e.g. 2=10.0.0.2:14600");
}

std::optional<unsigned long> number_in(const std::string& s, unsigned long lo, unsigned long hi) {
  unsigned long v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || v < lo || v > hi) return std::nullopt;
  return v;
}

}  // namespace

std::pair<MavId, PeerAddress> parse_peer(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) bad_peer(text, "no '='");
  const auto id = number_in(text.substr(0, eq), 1, kBroadcastId - 1);
  if (!id) bad_peer(text, "MAV id '" + text.substr(0, eq) + "' is not a number in 1..65534");
  const std::string where = text.substr(eq + 1);
  const auto colon = where.rfind(':');
  if (colon == std::string::npos) bad_peer(text, "no port");
  PeerAddress a;
  a.address = where.substr(0, colon);
  in_addr parsed{};
  if (inet_pton(AF_INET, a.address.c_str(), &parsed) != 1) bad_peer(text, "'" + a.address + "' is not an IPv4 address");
  const auto port = number_in(where.substr(colon + 1), 1, 65535);
  if (!port) bad_peer(text, "port '" + where.substr(colon + 1) + "' is not a number in 1..65535");
  a.port = static_cast<uint16_t>(*port);
  return {static_cast<MavId>(*id), a};
}

void PeerTable::add_static(MavId id, PeerAddress address) { entries_[id] = Entry{std::move(address), true}; }

PeerTable::Learned PeerTable::learn(MavId id, const PeerAddress& from) {
  const auto it = entries_.find(id);
  if (it == entries_.end()) {
    entries_[id] = Entry{from, false};
    return Learned::New;
  }
  if (it->second.is_static || it->second.address == from) return Learned::Nothing;
  it->second.address = from;
  return Learned::Moved;
}

std::optional<PeerAddress> PeerTable::find(MavId id) const {
  const auto it = entries_.find(id);
  if (it == entries_.end()) return std::nullopt;
  return it->second.address;
}

}  // namespace skyweave::companion
