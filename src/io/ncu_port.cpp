#include "skyweave/io/ncu_port.hpp"

#include <asio.hpp>
#include <array>
#include <iostream>
#include <optional>

#include "skyweave/core/settings.hpp"
#include "skyweave/io/ncu_wire.hpp"
#include "udp_drain.hpp"

namespace skyweave::io {

using asio::ip::udp;

struct NcuPort::Impl {
  Impl(engine::Simulation& s, MavId id, uint16_t p) : sim(s), mav(id), port(p), socket(io) {}

  void receive_all() {
    drain_udp(socket, buffer, [&](std::span<const uint8_t> bytes, const udp::endpoint& from) { handle(bytes, from); });
  }

  void handle(std::span<const uint8_t> bytes, const udp::endpoint& from) {
    auto decoded = decode_ncu(bytes);
    if (auto* why = std::get_if<std::string>(&decoded)) {
      if (counters.malformed++ == 0)
        std::cerr << "skyweave: MAV " << mav << " NCU port: dropping malformed datagrams (" << *why << ")\n";
      return;
    }
    auto& d = std::get<NcuDatagram>(decoded);
    if (d.header.src != mav) {
      // the agent speaks for this MAV only; a datagram for another one is a configuration mistake worth a word
      if (counters.wrong_source++ == 0)
        std::cerr << "skyweave: MAV " << mav << " NCU port: dropping datagrams with source id " << d.header.src
                  << " (this port is MAV " << mav << "'s)\n";
      return;
    }
    agent = from;  // replies go to whoever spoke last
    if (d.header.kind == NcuHeader::Kind::Hello) return;
    (void)sim.send_as(mav, d.header.dst, d.payload);
    ++counters.sent_in;
  }

  engine::Simulation& sim;
  MavId mav;
  uint16_t port;
  asio::io_context io;
  udp::socket socket;
  std::optional<udp::endpoint> agent;
  std::array<uint8_t, 65536> buffer{};
  Counters counters;
};

NcuPort::NcuPort(engine::Simulation& sim, MavId mav, uint16_t port, const std::string& where)
    : impl_(std::make_unique<Impl>(sim, mav, port)) {
  asio::error_code ec;
  impl_->socket.open(udp::v4(), ec);
  if (!ec) impl_->socket.bind(udp::endpoint(asio::ip::make_address_v4("127.0.0.1"), port), ec);
  if (ec) throw ConfigError(where + ": cannot bind udp:127.0.0.1:" + std::to_string(port) + ": " + ec.message());
  impl_->socket.non_blocking(true);
}

NcuPort::~NcuPort() = default;

void NcuPort::exchange(SimTime) { impl_->receive_all(); }

void NcuPort::send(uint64_t packet_id, MavId src, MavId dst, std::span<const uint8_t> payload, SimTime tx_time) {
  Impl& m = *impl_;
  if (!m.agent || payload.size() > kNcuMaxPayloadBytes) {
    ++m.counters.undeliverable;
    return;
  }
  NcuHeader h;
  h.src = src;
  h.dst = dst;
  h.packet_id = packet_id;
  h.send_time_ns = tx_time.count_ns();
  asio::error_code ec;
  m.socket.send_to(asio::buffer(encode_ncu(h, payload)), *m.agent, 0, ec);
  ++(ec ? m.counters.undeliverable : m.counters.delivered_out);
}

const NcuPort::Counters& NcuPort::counters() const { return impl_->counters; }

std::string NcuPort::description() const {
  return "MAV " + std::to_string(impl_->mav) + ": udp:127.0.0.1:" + std::to_string(impl_->port);
}

std::vector<std::unique_ptr<NcuPort>> attach_ncu_ports(engine::Simulation& sim) {
  std::vector<std::unique_ptr<NcuPort>> out;
  for (const auto& v : sim.scenario().vehicles) {
    if (!v.ncu_port) continue;
    auto p = std::make_unique<NcuPort>(sim, v.id, *v.ncu_port, v.ncu_port_where);
    sim.attach_ncu_port(v.id, p.get());
    sim.add_live_link(p.get());
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace skyweave::io
