#pragma once
// Progressive emulation of the network (the UB-ANC paper's "Extensibility" experiment, where two emulated MAVs
// talk over real radios): a bridged MAV's NCU on a real UDP socket, in the NCU framing of docs/ncu-protocol.md.
// The engine hands the bridge the MAV's packets for bridged links (engine::PacketPort, phase 4) and the bridge
// injects the datagrams arriving on its socket into the MAV's agent (engine::LiveLink::exchange, once per tick).
// The socket never blocks: a datagram the kernel does not take at once is dropped and counted.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "skyweave/engine/simulation.hpp"

namespace skyweave::io {

class NcuBridge final : public engine::LiveLink, public engine::PacketPort {
 public:
  struct Counters {
    uint64_t sent = 0;           // data datagrams handed to the kernel
    uint64_t send_failed = 0;    // refused at once (buffer full, no route, too large): the packet is lost
    uint64_t received = 0;       // data datagrams delivered to the MAV
    uint64_t malformed = 0;      // not NCU version 1 (decode_ncu said why)
    uint64_t not_for_us = 0;     // for another MAV id, or our own coming back
  };

  /// Binds `config.bind_host:bind_port` and resolves the peer; throws ConfigError naming `config.where` when
  /// either fails (e.g. the port is taken).
  NcuBridge(engine::Simulation& sim, MavId mav, const engine::NetBridgeConfig& config);
  ~NcuBridge() override;
  NcuBridge(const NcuBridge&) = delete;
  NcuBridge& operator=(const NcuBridge&) = delete;

  void exchange(SimTime now) override;
  void send(uint64_t packet_id, MavId src, MavId dst, std::span<const uint8_t> payload, SimTime tx_time) override;

  const Counters& counters() const;
  /// "MAV 1: udp:127.0.0.1:14601 -> 127.0.0.1:14602"
  std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Binds (and closes again) every socket the scenario's bridges and NCU ports (`ncu_port:`) need, all at once, and
/// resolves the peers, so a port in use or a bad address is a ConfigError naming the field before a run folder
/// exists. (Something else may still take a port in between; opening it then fails the same way.)
void check_network_sockets(const engine::ScenarioConfig& scenario);

/// A bridge for every vehicle whose scenario entry says `net: {bridge: ...}`, each attached to `sim` as its
/// PacketPort and LiveLink. Empty when no vehicle is bridged.
std::vector<std::unique_ptr<NcuBridge>> attach_bridges(engine::Simulation& sim);

}  // namespace skyweave::io
