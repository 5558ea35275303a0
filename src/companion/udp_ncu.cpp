#include "skyweave/companion/udp_ncu.hpp"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>

#include <array>
#include <asio.hpp>
#include <optional>

#include "skyweave/core/settings.hpp"

namespace skyweave::companion {
namespace {

using asio::ip::udp;

uint32_t ipv4_of(const std::string& dotted) {
  in_addr a{};
  if (inet_pton(AF_INET, dotted.c_str(), &a) != 1) return 0;
  return ntohl(a.s_addr);
}

std::string dotted(uint32_t host_order) {
  in_addr a{};
  a.s_addr = htonl(host_order);
  char buf[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &a, buf, sizeof buf);
  return buf;
}

/// The netmask of the interface that holds `address`, else of one whose subnet contains it (127.0.0.2 is lo's too:
/// Linux answers for all of 127.0.0.0/8).
std::optional<uint32_t> netmask_of(uint32_t address) {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return std::nullopt;
  std::optional<uint32_t> exact, containing;
  for (ifaddrs* i = list; i; i = i->ifa_next) {
    if (!i->ifa_addr || !i->ifa_netmask || i->ifa_addr->sa_family != AF_INET) continue;
    const uint32_t a = ntohl(reinterpret_cast<const sockaddr_in*>(i->ifa_addr)->sin_addr.s_addr);
    const uint32_t m = ntohl(reinterpret_cast<const sockaddr_in*>(i->ifa_netmask)->sin_addr.s_addr);
    if (a == address && !exact) exact = m;
    if ((a & m) == (address & m) && !containing) containing = m;
  }
  freeifaddrs(list);
  return exact ? exact : containing;
}

PeerAddress peer_of(const udp::endpoint& ep) { return {ep.address().to_string(), ep.port()}; }

}  // namespace

std::string subnet_broadcast(const std::string& address, const std::string& netmask) {
  return dotted(ipv4_of(address) | ~ipv4_of(netmask));
}

struct UdpNcu::Impl {
  Options opt;
  asio::io_context io;
  udp::socket unicast{io};
  std::optional<udp::socket> broadcast_rx;  // bound to the broadcast address (Linux delivers broadcasts only there)
  PeerTable peers;
  NcuStats stats;
  std::string broadcast_text;
  udp::endpoint broadcast_ep;
  uint32_t netmask = 0;
  std::vector<udp::endpoint> off_subnet_peers;  // configured peers a subnet broadcast does not reach
  std::array<uint8_t, 65536> buf{};

  explicit Impl(Options o) : opt(std::move(o)) {}

  [[noreturn]] void fail(const std::string& what, const asio::error_code& ec) const {
    throw ConfigError("--net udp:" + opt.bind_address + ":" + std::to_string(opt.port) + ": " + what + ": " +
                      ec.message());
  }

  /// `shared`: several agents on one host may bind it (the broadcast address); the unicast address must be ours alone,
  /// so a second agent on it fails loudly instead of silently splitting the traffic.
  void open(udp::socket& s, const udp::endpoint& at, const std::string& what, bool shared) {
    asio::error_code ec;
    s.open(udp::v4(), ec);
    if (!ec && shared) s.set_option(udp::socket::reuse_address(true), ec);
    if (!ec) s.set_option(asio::socket_base::broadcast(true), ec);
    if (!ec) s.bind(at, ec);
    if (!ec) s.non_blocking(true, ec);
    if (ec) fail("cannot bind " + what + " " + at.address().to_string() + ":" + std::to_string(at.port()), ec);
  }

  void setup() {
    const uint32_t bind = ipv4_of(opt.bind_address);
    if (bind != 0) netmask = netmask_of(bind).value_or(0xFFFFFFFFu);
    // 0.0.0.0, or an address no interface holds: the limited broadcast (the whole local link)
    const uint32_t bcast = bind == 0 || netmask == 0xFFFFFFFFu ? 0xFFFFFFFFu : (bind | ~netmask);
    broadcast_text = dotted(bcast);
    broadcast_ep = udp::endpoint(asio::ip::make_address_v4(bcast), opt.port);
    open(unicast, udp::endpoint(asio::ip::make_address_v4(bind), opt.port), "the NCU socket to", false);
    if (bind != 0) {
      broadcast_rx.emplace(io);
      open(*broadcast_rx, broadcast_ep, "the broadcast socket to", true);
    }
    for (const auto& [id, a] : opt.peers) {
      peers.add_static(id, a);
      const uint32_t peer = ipv4_of(a.address);
      if (bind == 0 || (peer & netmask) != (bind & netmask))
        off_subnet_peers.emplace_back(asio::ip::make_address_v4(peer), a.port);
    }
  }

  bool send_to(const std::vector<uint8_t>& d, const udp::endpoint& to) {
    asio::error_code ec;
    unicast.send_to(asio::buffer(d), to, 0, ec);
    if (ec) ++stats.send_errors;
    return !ec;
  }

  void read_all(udp::socket& s, std::vector<io::NcuDatagram>& out, std::vector<Discovery>& discoveries) {
    for (;;) {
      udp::endpoint from;
      asio::error_code ec;
      const size_t n = s.receive_from(asio::buffer(buf), from, 0, ec);
      if (ec == asio::error::would_block || ec == asio::error::try_again) return;
      if (ec) continue;  // an ICMP error for an earlier send: nothing to read, keep draining
      handle(std::span<const uint8_t>(buf.data(), n), from, out, discoveries);
    }
  }

  void handle(std::span<const uint8_t> bytes, const udp::endpoint& from, std::vector<io::NcuDatagram>& out,
              std::vector<Discovery>& discoveries) {
    auto decoded = io::decode_ncu(bytes);
    if (auto* why = std::get_if<std::string>(&decoded)) {
      ++stats.malformed;
      stats.last_malformed = *why + " (from " + peer_of(from).text() + ")";
      return;
    }
    auto& d = std::get<io::NcuDatagram>(decoded);
    if (d.header.src == opt.id) {
      ++stats.own_echoes;
      return;
    }
    const PeerTable::Learned learned = peers.learn(d.header.src, peer_of(from));
    if (learned != PeerTable::Learned::Nothing) discoveries.push_back({d.header.src, peer_of(from), learned});
    if (d.header.kind == io::NcuHeader::Kind::Hello) {
      ++stats.hellos_received;
      return;
    }
    if (d.header.dst != opt.id && d.header.dst != kBroadcastId) {
      ++stats.wrong_destination;
      return;
    }
    ++stats.received;
    out.push_back(std::move(d));
  }
};

UdpNcu::UdpNcu(Options options) : impl_(std::make_unique<Impl>(std::move(options))) { impl_->setup(); }
UdpNcu::~UdpNcu() = default;

UdpNcu::SendResult UdpNcu::send(const io::NcuHeader& h, std::span<const uint8_t> payload) {
  Impl& k = *impl_;
  const std::vector<uint8_t> d = io::encode_ncu(h, payload);
  if (h.dst == kBroadcastId) {
    bool ok = k.send_to(d, k.broadcast_ep);
    for (const auto& p : k.off_subnet_peers) ok = k.send_to(d, p) && ok;
    ++k.stats.sent;
    return ok ? SendResult::Sent : SendResult::Failed;
  }
  const auto to = k.peers.find(h.dst);
  if (!to) {
    ++k.stats.no_route;
    return SendResult::NoRoute;
  }
  if (!k.send_to(d, udp::endpoint(asio::ip::make_address_v4(to->address), to->port))) return SendResult::Failed;
  ++k.stats.sent;
  return SendResult::Sent;
}

void UdpNcu::send_hello(int64_t now_ns) {
  io::NcuHeader h;
  h.kind = io::NcuHeader::Kind::Hello;
  h.src = impl_->opt.id;
  h.dst = kBroadcastId;
  h.send_time_ns = now_ns;
  if (impl_->send_to(io::encode_ncu(h, {}), impl_->broadcast_ep)) ++impl_->stats.hellos_sent;
}

void UdpNcu::receive(std::vector<io::NcuDatagram>& out, std::vector<Discovery>& discoveries) {
  impl_->read_all(impl_->unicast, out, discoveries);
  if (impl_->broadcast_rx) impl_->read_all(*impl_->broadcast_rx, out, discoveries);
}

std::vector<int> UdpNcu::native_handles() const {
  std::vector<int> fds{impl_->unicast.native_handle()};
  if (impl_->broadcast_rx) fds.push_back(impl_->broadcast_rx->native_handle());
  return fds;
}

const PeerTable& UdpNcu::peers() const { return impl_->peers; }
const NcuStats& UdpNcu::stats() const { return impl_->stats; }
const std::string& UdpNcu::broadcast_address() const { return impl_->broadcast_text; }

std::string UdpNcu::local_address() const {
  asio::error_code ec;
  const auto ep = impl_->unicast.local_endpoint(ec);
  return ec ? std::string() : peer_of(ep).text();
}

}  // namespace skyweave::companion
