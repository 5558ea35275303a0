#pragma once
// External agents: an emulated MAV's NCU on a local UDP port (scenario `ncu_port: PORT`), in the NCU framing of
// docs/ncu-protocol.md, so a mission written in another language (a pymavlink or MAVSDK script flying the vehicle
// through its ground-station port, plus a UDP socket) takes part in an emulated run. Datagrams arriving with the
// MAV's own id as source go into the simulated network as that MAV's packets; every packet delivered to the MAV
// goes to whoever sent the port a datagram last (a hello is enough). Polled once per tick, never blocking.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "skyweave/engine/simulation.hpp"

namespace skyweave::io {

class NcuPort final : public engine::LiveLink, public engine::PacketPort {
 public:
  struct Counters {
    uint64_t sent_in = 0;         // data datagrams sent into the network as the MAV's packets
    uint64_t delivered_out = 0;   // deliveries forwarded to the external agent
    uint64_t undeliverable = 0;   // deliveries while no agent had written to the port yet, or the send failed
    uint64_t malformed = 0;       // not NCU version 1
    uint64_t wrong_source = 0;    // a source id other than the MAV's
  };

  /// Binds 127.0.0.1:`port`; throws ConfigError naming `where` when it cannot.
  NcuPort(engine::Simulation& sim, MavId mav, uint16_t port, const std::string& where);
  ~NcuPort() override;
  NcuPort(const NcuPort&) = delete;
  NcuPort& operator=(const NcuPort&) = delete;

  void exchange(SimTime now) override;
  /// A packet delivered to the MAV (the engine calls it as the agent receives it).
  void send(uint64_t packet_id, MavId src, MavId dst, std::span<const uint8_t> payload, SimTime tx_time) override;

  const Counters& counters() const;
  std::string description() const;  // "MAV 3: udp:127.0.0.1:14700"

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A port for every vehicle whose scenario entry has `ncu_port:`, attached to `sim`. Empty when none has.
std::vector<std::unique_ptr<NcuPort>> attach_ncu_ports(engine::Simulation& sim);

}  // namespace skyweave::io
