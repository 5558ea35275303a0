#pragma once
// The NCU of a MAV on a real network: packets to other MAVs as UDP datagrams in the NCU wire format
// (io/ncu_wire.hpp), unicast through the peer table, broadcast to the subnet's broadcast address, and a hello each
// second so the others learn where this MAV is. Non-blocking: receive() reads what is waiting and returns.
// Addressing rules: docs/ncu-protocol.md.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "skyweave/companion/peer_table.hpp"
#include "skyweave/io/ncu_wire.hpp"

namespace skyweave::companion {

struct NcuStats {
  uint64_t sent = 0;               // data packets handed to the socket (a broadcast counts once)
  uint64_t received = 0;           // data packets for this MAV (or broadcast) returned by receive()
  uint64_t hellos_sent = 0;
  uint64_t hellos_received = 0;
  uint64_t malformed = 0;          // datagrams decode_ncu refused
  uint64_t own_echoes = 0;         // our own broadcasts coming back
  uint64_t wrong_destination = 0;  // data for another MAV id
  uint64_t no_route = 0;           // unicasts to a MAV the peer table does not know
  uint64_t send_errors = 0;        // the socket refused a datagram (no route to host, ...)
  std::string last_malformed;      // the latest reason, with the sender's address
};

/// The broadcast address of the IPv4 subnet `address`/`netmask` (dotted quads): address | ~netmask.
std::string subnet_broadcast(const std::string& address, const std::string& netmask);

class UdpNcu {
 public:
  struct Options {
    MavId id = 0;
    std::string bind_address;  // dotted IPv4; 0.0.0.0 = every interface
    uint16_t port = 0;
    std::vector<std::pair<MavId, PeerAddress>> peers;  // --peer
  };
  enum class SendResult { Sent, NoRoute, Failed };
  /// A datagram that changed the peer table (for events.csv).
  struct Discovery {
    MavId id = 0;
    PeerAddress address;
    PeerTable::Learned what = PeerTable::Learned::New;
  };

  /// Opens and binds the sockets; throws ConfigError("--net udp:ADDR:PORT: cannot bind ...: why") when it cannot.
  explicit UdpNcu(Options options);
  ~UdpNcu();
  UdpNcu(const UdpNcu&) = delete;
  UdpNcu& operator=(const UdpNcu&) = delete;

  /// Sends one data packet (h.kind Data, h.src this MAV). Broadcasts go to the broadcast address and to each
  /// configured peer outside its subnet; unicasts to the peer table's address (NoRoute when there is none).
  SendResult send(const io::NcuHeader& h, std::span<const uint8_t> payload);
  /// A hello (kind 1) to the broadcast address, stamped `now_ns`.
  void send_hello(int64_t now_ns);
  /// Reads every waiting datagram: data for this MAV or broadcast is appended to `out`; hellos and data teach the
  /// peer table (changes appended to `discoveries`); everything else is counted and dropped.
  void receive(std::vector<io::NcuDatagram>& out, std::vector<Discovery>& discoveries);
  /// The sockets' file descriptors, to sleep in poll(2) until a datagram arrives.
  std::vector<int> native_handles() const;

  const PeerTable& peers() const;
  const NcuStats& stats() const;
  const std::string& broadcast_address() const;
  /// The unicast socket's bound address ("10.77.0.1:14600").
  std::string local_address() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skyweave::companion
