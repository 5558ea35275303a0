#include "skyweave/io/gcs_links.hpp"

#include <asio.hpp>
#include <deque>
#include <iostream>
#include <map>
#include <vector>

#include "skyweave/autopilot/copter.hpp"
#include "skyweave/core/settings.hpp"

namespace skyweave::io {
namespace {

using asio::ip::tcp;
using asio::ip::udp;

// A ground station that stops reading must not stall the simulation: frames wait in a bounded per-client backlog
// written without blocking. When it is full the oldest whole frames go first (stale telemetry is worth least; the
// frame being written stays whole), counted and reported once; a client that has taken no byte for
// kStalledClientLimit of simulated time while frames wait is disconnected (it can reconnect), so a frozen ground
// station costs a bounded amount of memory and work. ArduPilot likewise never blocks on a link: it skips messages
// the port has no room for (GCS_MAVLINK::txspace()).
constexpr size_t kMaxBacklogBytes = 64 * 1024;
// MAVLink system ids are 1..255: a MAV above that shares its flight controller's system id with a lower MAV
// (mavlink_sysid_of, core/ids.hpp). Its own TCP port carries it alone, so there it is a vehicle like any other; the
// one shared UDP link would show two vehicles under one system id, so it carries MAVs 1..255 only.
constexpr Duration kStalledClientLimit = Duration::s(60);
// The kernel's share of a client's backlog, fixed: Linux otherwise grows a TCP send buffer (tcp_wmem, up to 4 MiB)
// as ACKs arrive in wall-clock time, so when a slow ground station's frames start being dropped, and how stale the
// telemetry it finally reads is, would depend on the machine's load. The kernel doubles the value for bookkeeping.
constexpr int kClientSendBufferBytes = 64 * 1024;
// What one tick takes in from one TCP client, and datagrams from the shared UDP link: reading "until the socket is
// empty" never ended under an endless flood (the engine stopped and ignored SIGINT). 16 KiB a tick at 400 Hz is
// 6.4 MB/s, hundreds of times a ground station's needs (a 115200-baud telemetry radio carries 11.5 kB/s); the rest
// waits in the kernel, whose full buffer then slows the sender (TCP) or drops its datagrams (UDP).
constexpr size_t kMaxInboundBytesPerTick = 16 * 1024;
constexpr int kMaxDatagramsPerTick = 64;

struct TcpClient {
  tcp::socket socket;
  autopilot::Copter::ChannelId channel;
  bool open = true;
  bool warned = false;  // the one-time "dropping unsigned frames" hint was printed
  std::deque<std::vector<uint8_t>> backlog{};  // whole frames the socket has not taken yet, oldest first
  size_t head_written = 0;                      // bytes of backlog.front() already written
  size_t backlog_bytes = 0;
  uint64_t dropped_frames = 0;
  SimTime last_progress{};                      // when the client last took a byte (or had nothing waiting)
};

void drop_oldest(TcpClient& c, MavId id) {
  const size_t victim = c.head_written > 0 ? 1 : 0;  // never tear the frame being written
  if (victim >= c.backlog.size()) return;
  c.backlog_bytes -= c.backlog[victim].size();
  c.backlog.erase(c.backlog.begin() + static_cast<std::ptrdiff_t>(victim));
  if (c.dropped_frames++ == 0)
    std::cerr << "skyweave: MAV " << id << " TCP client is not reading fast enough: dropping its oldest telemetry "
              << "(disconnected after " << kStalledClientLimit.seconds() << " s of simulated time without reading)\n";
}

void queue_frames(TcpClient& c, const mavlink::FrameBuffer& out, MavId id) {
  out.for_each_frame([&](std::span<const uint8_t> f) {
    c.backlog.emplace_back(f.begin(), f.end());
    c.backlog_bytes += f.size();
    while (c.backlog_bytes > kMaxBacklogBytes && c.backlog.size() > 1) drop_oldest(c, id);
  });
}

/// Writes as much of the backlog as the socket takes now; false when the connection is broken.
bool flush_backlog(TcpClient& c, SimTime now) {
  while (!c.backlog.empty()) {
    const std::vector<uint8_t>& head = c.backlog.front();
    asio::error_code ec;
    const size_t n = c.socket.write_some(asio::buffer(head.data() + c.head_written, head.size() - c.head_written), ec);
    if (ec == asio::error::would_block || ec == asio::error::try_again) return true;
    if (ec) return false;
    c.last_progress = now;
    c.head_written += n;
    if (c.head_written == head.size()) {
      c.backlog_bytes -= head.size();
      c.backlog.pop_front();
      c.head_written = 0;
    }
  }
  c.last_progress = now;
  return true;
}

bool stalled(const TcpClient& c, SimTime now) { return !c.backlog.empty() && now - c.last_progress > kStalledClientLimit; }

struct MavServer {
  MavId id = 0;
  autopilot::Copter* copter = nullptr;
  std::unique_ptr<tcp::acceptor> acceptor;
  std::vector<std::unique_ptr<TcpClient>> clients;
  autopilot::Copter::ChannelId udp_channel = -1;
  bool udp_warned = false;
  int port = 0;
};

/// With a signing key a ground-station link requires signatures unless --signing-links leaves its kind open (the
/// agent's link never does, see copter.hpp).
autopilot::ChannelOptions gcs_channel_options(const autopilot::Copter& copter, bool kind_requires_signing) {
  return autopilot::ChannelOptions{.require_signing = copter.has_signing_key() && kind_requires_signing};
}

/// Says once per link that frames are being dropped, since a ground station without the key only sees silence.
void warn_if_dropping(const MavServer& m, autopilot::Copter::ChannelId ch, bool& warned, const char* link) {
  if (warned) return;
  const autopilot::SigningStats s = m.copter->signing_stats(ch);
  if (s.dropped() == 0) return;
  warned = true;
  std::cerr << "skyweave: MAV " << m.id << " " << link << ": dropping MAVLink frames that are not signed with the signing key ("
            << s.unsigned_dropped << " unsigned, " << s.bad_signature << " bad signature, " << s.replayed << " replayed, "
            << s.too_old << " too old so far); give the ground station the same key\n";
}

asio::ip::address bind_address_of(const GcsOptions& o) {
  asio::error_code ec;
  const auto address = asio::ip::make_address(o.bind_address, ec);
  if (ec) throw ConfigError("--gcs-bind " + o.bind_address + ": not an IP address (e.g. 127.0.0.1 or 0.0.0.0)");
  return address;
}

int tcp_port_for(const GcsOptions& o, MavId id) {
  const int port = o.tcp_base_port + 10 * (id - 1);
  if (port > 65535)
    throw ConfigError("--gcs-tcp-port " + std::to_string(o.tcp_base_port) + ": the ground-station TCP port of MAV " +
                      std::to_string(id) + " would be " + std::to_string(port) + ", beyond 65535");
  return port;
}

// A listening socket for one MAV's ground stations. The backlog is the system's maximum (SOMAXCONN): with a small
// one, most of a burst of simultaneous connects waited for the kernel's SYN retries.
std::unique_ptr<tcp::acceptor> open_listener(asio::io_context& io, const asio::ip::address& address, int port, MavId id) {
  asio::error_code ec;
  auto acceptor = std::make_unique<tcp::acceptor>(io);
  const tcp::endpoint ep(address, static_cast<uint16_t>(port));
  acceptor->open(ep.protocol(), ec);
  if (!ec) acceptor->set_option(tcp::acceptor::reuse_address(true), ec);
  if (!ec) acceptor->bind(ep, ec);
  if (!ec) acceptor->listen(asio::socket_base::max_listen_connections, ec);
  if (ec)
    throw ConfigError("cannot listen on " + address.to_string() + ":" + std::to_string(port) + " for MAV " +
                      std::to_string(id) + ": " + ec.message());
  acceptor->non_blocking(true);
  return acceptor;
}

udp::endpoint udp_target_of(const std::string& t) {
  const auto colon = t.rfind(':');
  asio::error_code ec;
  const auto host = asio::ip::make_address(t.substr(0, colon), ec);
  // named: `end` points into it (into a temporary it would dangle; found by AddressSanitizer, make sanitize)
  const std::string port_text = t.substr(colon + 1);
  char* end = nullptr;
  const long port = std::strtol(port_text.c_str(), &end, 10);
  if (ec || *end != '\0' || port <= 0 || port > 65535)
    throw ConfigError("--gcs udp:" + t + ": bad address (expected HOST:PORT)");
  return udp::endpoint(host, static_cast<uint16_t>(port));
}

}  // namespace

void check_gcs_options(const GcsOptions& o, const std::vector<MavId>& ids) {
  const auto address = bind_address_of(o);
  if (o.udp_target) (void)udp_target_of(*o.udp_target);
  if (o.tcp_base_port <= 0) return;
  asio::io_context io;
  for (const MavId id : ids) (void)open_listener(io, address, tcp_port_for(o, id), id);  // closed again at once
}

SigningLinks parse_signing_links(const std::string& text) {
  if (text == "none") return SigningLinks{.tcp = false, .udp = false};
  SigningLinks out{.tcp = false, .udp = false};
  size_t from = 0;
  for (;;) {
    const size_t comma = text.find(',', from);
    const std::string kind = text.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
    if (kind == "tcp") out.tcp = true;
    else if (kind == "udp") out.udp = true;
    else throw ConfigError("--signing-links " + text + ": '" + kind + "' is not a link kind (expected tcp, udp, tcp,udp or none)");
    if (comma == std::string::npos) return out;
    from = comma + 1;
  }
}

std::string parse_gcs_udp_spec(const std::string& spec) {
  const std::string prefix = "udp:";
  if (spec.compare(0, prefix.size(), prefix) != 0 || spec.find(':', prefix.size()) == std::string::npos)
    throw ConfigError("--gcs " + spec + ": expected udp:HOST:PORT, e.g. udp:127.0.0.1:14550");
  return spec.substr(prefix.size());
}

struct GcsLinks::Impl {
  asio::io_context io;
  std::vector<MavId> off_udp;  // MAVs above 255 when there is a UDP link: their system ids repeat lower MAVs'
  uint64_t dropped_frames = 0;  // of clients already gone
  std::vector<MavServer> mavs;
  std::unique_ptr<udp::socket> udp_socket;
  udp::endpoint udp_peer;
  std::array<uint8_t, 2048> buf{};
  SigningLinks signing;

  void accept_pending(MavServer& m, SimTime now) {
    if (!m.acceptor) return;
    for (;;) {
      asio::error_code ec;
      tcp::socket s(io);
      m.acceptor->accept(s, ec);
      if (ec) return;  // would_block: nobody waiting
      s.non_blocking(true);
      s.set_option(tcp::no_delay(true), ec);
      s.set_option(asio::socket_base::send_buffer_size(kClientSendBufferBytes), ec);
      auto client = std::make_unique<TcpClient>(TcpClient{std::move(s), m.copter->open_channel(gcs_channel_options(*m.copter, signing.tcp))});
      client->last_progress = now;
      m.clients.push_back(std::move(client));
    }
  }

  void pump_tcp(MavServer& m, SimTime now) {
    for (auto& c : m.clients) {
      if (!c->open) continue;
      // inbound: what the client sent since the last tick, up to the per-tick limit
      for (size_t taken = 0; taken < kMaxInboundBytesPerTick;) {
        asio::error_code ec;
        const size_t n = c->socket.read_some(asio::buffer(buf), ec);
        if (ec == asio::error::would_block) break;
        if (ec || n == 0) {
          c->open = false;
          break;
        }
        m.copter->receive(c->channel, std::span<const uint8_t>(buf.data(), n));
        taken += n;
      }
      // outbound: the frames the flight controller produced for this client
      warn_if_dropping(m, c->channel, c->warned, "TCP client");
      auto& out = m.copter->outbox(c->channel);
      if (c->open) {
        queue_frames(*c, out, m.id);
        if (!flush_backlog(*c, now)) c->open = false;
      }
      out.clear();
      if (c->open && stalled(*c, now)) {
        std::cerr << "skyweave: MAV " << m.id << " TCP client took nothing for " << kStalledClientLimit.seconds()
                  << " s of simulated time (" << c->dropped_frames << " frames dropped): disconnected\n";
        c->open = false;
      }
      if (!c->open) dropped_frames += c->dropped_frames;
      if (!c->open) {
        m.copter->close_channel(c->channel);
        asio::error_code ignored;
        c->socket.close(ignored);
      }
    }
    std::erase_if(m.clients, [](const auto& c) { return !c->open; });
  }

  void pump_udp() {
    if (!udp_socket) return;
    for (int read = 0; read < kMaxDatagramsPerTick; ++read) {
      asio::error_code ec;
      udp::endpoint from;
      const size_t n = udp_socket->receive_from(asio::buffer(buf), from, 0, ec);
      if (ec) break;
      udp_peer = from;  // reply to whoever talks to us, as ArduPilot does
      for (auto& m : mavs)
        if (m.udp_channel >= 0) m.copter->receive(m.udp_channel, std::span<const uint8_t>(buf.data(), n));
    }
    for (auto& m : mavs) {
      if (m.udp_channel < 0) continue;
      warn_if_dropping(m, m.udp_channel, m.udp_warned, "UDP link");
      auto& out = m.copter->outbox(m.udp_channel);
      out.for_each_frame([&](std::span<const uint8_t> f) {
        asio::error_code ec;
        udp_socket->send_to(asio::buffer(f.data(), f.size()), udp_peer, 0, ec);
      });
      out.clear();
    }
  }
};

GcsLinks::GcsLinks(engine::Simulation& sim, const GcsOptions& o) : impl_(std::make_unique<Impl>()) {
  Impl& k = *impl_;
  k.signing = o.signing;
  const auto address = bind_address_of(o);
  for (MavId id : sim.builtin_vehicle_ids()) {  // an external flight controller has ground-station ports of its own
    MavServer m;
    m.id = id;
    m.copter = &sim.copter(id);
    if (o.tcp_base_port > 0) {
      m.port = tcp_port_for(o, id);
      m.acceptor = open_listener(k.io, address, m.port, id);
    }
    k.mavs.push_back(std::move(m));
  }
  if (o.udp_target) {
    k.udp_peer = udp_target_of(*o.udp_target);
    // a ground station on this machine is answered from loopback only, so no other host can take the link over
    // (it follows the last sender, as ArduPilot does); a remote one needs a socket on every interface
    const auto local = k.udp_peer.address().is_loopback() ? asio::ip::address(asio::ip::address_v4::loopback())
                                                           : asio::ip::address(asio::ip::address_v4::any());
    k.udp_socket = std::make_unique<udp::socket>(k.io, udp::endpoint(local, 0));
    k.udp_socket->non_blocking(true);
    for (auto& m : k.mavs) {
      if (m.id <= kMaxSysidMavId)
        m.udp_channel = m.copter->open_channel(gcs_channel_options(*m.copter, o.signing.udp));
      else
        k.off_udp.push_back(m.id);
    }
  }
}

GcsLinks::~GcsLinks() = default;

void GcsLinks::exchange(SimTime now) {
  for (auto& m : impl_->mavs) {
    impl_->accept_pending(m, now);
    impl_->pump_tcp(m, now);
  }
  impl_->pump_udp();
}

const std::vector<MavId>& GcsLinks::not_on_udp() const { return impl_->off_udp; }

size_t GcsLinks::client_count() const {
  size_t n = 0;
  for (const auto& m : impl_->mavs) n += m.clients.size();
  return n;
}

uint64_t GcsLinks::dropped_frames() const {
  uint64_t n = impl_->dropped_frames;
  for (const auto& m : impl_->mavs)
    for (const auto& c : m.clients) n += c->dropped_frames;
  return n;
}

int GcsLinks::tcp_port_of(MavId id) const {
  for (const auto& m : impl_->mavs)
    if (m.id == id) return m.port;
  return 0;
}

}  // namespace skyweave::io
