#include "skyweave/io/ncu_bridge.hpp"

#include <asio.hpp>
#include <array>
#include <iostream>

#include "skyweave/core/settings.hpp"
#include "skyweave/io/ncu_wire.hpp"
#include "udp_drain.hpp"

namespace skyweave::io {
namespace {

using asio::ip::udp;

// a hello once per second of run time lets a `skyweave agent` at the peer learn this socket's address
// (docs/ncu-protocol.md, "Discovery and addressing")
constexpr Duration kHelloPeriod = Duration::s(1);

udp::endpoint resolve(asio::io_context& io, const std::string& host, uint16_t port, const std::string& where,
                      const char* what) {
  asio::error_code ec;
  udp::resolver resolver(io);
  const auto results = resolver.resolve(udp::v4(), host, std::to_string(port), ec);
  if (ec || results.empty())
    throw ConfigError(where + ": cannot resolve the " + what + " '" + host + "': " + (ec ? ec.message() : "no address"));
  return *results.begin();
}

/// A UDP socket bound to `local`; ConfigError naming `where` when it cannot be.
udp::socket bind_udp(asio::io_context& io, const udp::endpoint& local, const std::string& where) {
  udp::socket socket(io);
  asio::error_code ec;
  socket.open(udp::v4(), ec);
  if (!ec) socket.bind(local, ec);
  if (ec)
    throw ConfigError(where + ": cannot bind udp:" + local.address().to_string() + ":" + std::to_string(local.port()) +
                      ": " + ec.message());
  return socket;
}

}  // namespace

void check_network_sockets(const engine::ScenarioConfig& scenario) {
  asio::io_context io;
  std::vector<udp::socket> held;  // all open together: two vehicles on one port fail here too
  for (const auto& v : scenario.vehicles) {
    if (v.bridge) {
      const auto& b = *v.bridge;
      (void)resolve(io, b.peer_host, b.peer_port, b.where, "peer");
      held.push_back(bind_udp(io, resolve(io, b.bind_host, b.bind_port, b.where, "bridge address"), b.where));
    }
    if (v.ncu_port)
      held.push_back(bind_udp(io, udp::endpoint(asio::ip::make_address_v4("127.0.0.1"), *v.ncu_port), v.ncu_port_where));
  }
}

struct NcuBridge::Impl {
  Impl(engine::Simulation& s, MavId id, const engine::NetBridgeConfig& c) : sim(s), mav(id), config(c), socket(io) {}

  void send_datagram(const std::vector<uint8_t>& datagram) {
    asio::error_code ec;
    socket.send_to(asio::buffer(datagram), peer, 0, ec);
    if (ec) {
      ++counters.send_failed;
    } else if (static_cast<NcuHeader::Kind>(datagram[5]) == NcuHeader::Kind::Data) {
      ++counters.sent;
    }
  }

  void hello_if_due(SimTime now) {
    if (next_hello && now < *next_hello) return;
    NcuHeader h;
    h.kind = NcuHeader::Kind::Hello;
    h.src = mav;
    h.dst = kBroadcastId;
    h.send_time_ns = now.count_ns();
    send_datagram(encode_ncu(h, {}));
    next_hello = now + kHelloPeriod;
  }

  void receive_all() {
    drain_udp(socket, buffer, [&](std::span<const uint8_t> bytes, const udp::endpoint&) { handle(bytes); });
  }

  void handle(std::span<const uint8_t> bytes) {
    auto decoded = decode_ncu(bytes);
    if (auto* why = std::get_if<std::string>(&decoded)) {
      if (counters.malformed++ == 0)
        std::cerr << "skyweave: MAV " << mav << " bridge: dropping malformed datagrams (" << *why << ")\n";
      return;
    }
    auto& d = std::get<NcuDatagram>(decoded);
    if (d.header.kind == NcuHeader::Kind::Hello) return;
    if (d.header.src == mav) {
      ++counters.not_for_us;
      return;
    }
    if (!sim.inject(mav, d.header.packet_id, d.header.src, d.header.dst, std::move(d.payload),
                    SimTime() + Duration::ns(d.header.send_time_ns))) {
      ++counters.not_for_us;
      return;
    }
    ++counters.received;
  }

  engine::Simulation& sim;
  MavId mav;
  engine::NetBridgeConfig config;
  asio::io_context io;
  udp::socket socket;
  udp::endpoint peer;
  std::optional<SimTime> next_hello;
  std::array<uint8_t, 65536> buffer{};
  Counters counters;
};

NcuBridge::NcuBridge(engine::Simulation& sim, MavId mav, const engine::NetBridgeConfig& config)
    : impl_(std::make_unique<Impl>(sim, mav, config)) {
  Impl& m = *impl_;
  const udp::endpoint local = resolve(m.io, config.bind_host, config.bind_port, config.where, "bridge address");
  m.peer = resolve(m.io, config.peer_host, config.peer_port, config.where, "peer");
  m.socket = bind_udp(m.io, local, config.where);
  m.socket.non_blocking(true);
}

NcuBridge::~NcuBridge() = default;

void NcuBridge::exchange(SimTime now) {
  impl_->receive_all();
  impl_->hello_if_due(now);
}

void NcuBridge::send(uint64_t packet_id, MavId src, MavId dst, std::span<const uint8_t> payload, SimTime tx_time) {
  if (payload.size() > kNcuMaxPayloadBytes) {
    ++impl_->counters.send_failed;  // does not fit one datagram of the framing
    return;
  }
  NcuHeader h;
  h.src = src;
  h.dst = dst;
  h.packet_id = packet_id;
  h.send_time_ns = tx_time.count_ns();
  impl_->send_datagram(encode_ncu(h, payload));
}

const NcuBridge::Counters& NcuBridge::counters() const { return impl_->counters; }

std::string NcuBridge::description() const {
  const auto& c = impl_->config;
  return "MAV " + std::to_string(impl_->mav) + ": udp:" + c.bind_host + ":" + std::to_string(c.bind_port) + " -> " +
         c.peer_host + ":" + std::to_string(c.peer_port);
}

std::vector<std::unique_ptr<NcuBridge>> attach_bridges(engine::Simulation& sim) {
  std::vector<std::unique_ptr<NcuBridge>> out;
  for (const auto& v : sim.scenario().vehicles) {
    if (!v.bridge) continue;
    auto b = std::make_unique<NcuBridge>(sim, v.id, *v.bridge);
    sim.attach_bridge(v.id, b.get());
    sim.add_live_link(b.get());
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace skyweave::io
