#pragma once
// Where each MAV of the swarm is on the real network: MAV id -> UDP address. Static entries come from the command
// line (--peer ID=ADDR:PORT) and never change; the others are learned from the hellos and packets that arrive
// (docs/ncu-protocol.md, "Discovery and addressing").
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "skyweave/core/ids.hpp"

namespace skyweave::companion {

struct PeerAddress {
  std::string address;  // dotted IPv4
  uint16_t port = 0;
  std::string text() const { return address + ":" + std::to_string(port); }
  bool operator==(const PeerAddress&) const = default;
};

/// "ID=ADDR:PORT" as given to --peer: ID a MAV id (1..65534), ADDR a dotted IPv4 address. Throws ConfigError
/// ("--peer 'x': why; expected ID=ADDR:PORT, e.g. 2=10.0.0.2:14600").
std::pair<MavId, PeerAddress> parse_peer(const std::string& text);

class PeerTable {
 public:
  struct Entry {
    PeerAddress address;
    bool is_static = false;
  };
  enum class Learned { Nothing, New, Moved };

  /// A configured peer (replaces any earlier entry for `id`).
  void add_static(MavId id, PeerAddress address);
  /// A datagram from `id` arrived from `from`: a new MAV is added, a known one that moved is updated; static entries
  /// stay as configured (a configured address is the operator's word).
  Learned learn(MavId id, const PeerAddress& from);
  std::optional<PeerAddress> find(MavId id) const;
  const std::map<MavId, Entry>& entries() const { return entries_; }

 private:
  std::map<MavId, Entry> entries_;
};

}  // namespace skyweave::companion
