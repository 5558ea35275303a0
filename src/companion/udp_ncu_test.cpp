// The companion NCU over loopback: two MAVs on 127.0.0.1 and 127.0.0.2 (both on lo, whose broadcast address is
// 127.255.255.255) sharing one port, as agents on a real subnet do. Discovery by hello, unicast through the peer
// table, broadcast, and bad datagrams counted, never fatal.
#include "skyweave/companion/udp_ncu.hpp"

#include <gtest/gtest.h>

#include <asio.hpp>
#include <chrono>
#include <functional>
#include <thread>

#include "skyweave/core/settings.hpp"

namespace skyweave::companion {
namespace {

using asio::ip::udp;
using namespace std::chrono_literals;

/// A UDP port free on 127.0.0.1 right now (the kernel's pick).
uint16_t free_port() {
  asio::io_context io;
  udp::socket s(io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  return s.local_endpoint().port();
}

UdpNcu::Options options(MavId id, const std::string& address, uint16_t port) {
  UdpNcu::Options o;
  o.id = id;
  o.bind_address = address;
  o.port = port;
  return o;
}

struct Inbox {
  std::vector<io::NcuDatagram> data;
  std::vector<UdpNcu::Discovery> discoveries;
};

/// Receives on `ncu` until `done` (bounded: 5 s of wall time).
bool receive_until(UdpNcu& ncu, Inbox& in, const std::function<bool()>& done) {
  const auto limit = std::chrono::steady_clock::now() + 5s;
  while (std::chrono::steady_clock::now() < limit) {
    ncu.receive(in.data, in.discoveries);
    if (done()) return true;
    std::this_thread::sleep_for(1ms);
  }
  return false;
}

std::vector<uint8_t> bytes(const std::string& s) { return {s.begin(), s.end()}; }

io::NcuHeader data_to(MavId src, MavId dst, uint64_t packet_id) {
  io::NcuHeader h;
  h.src = src;
  h.dst = dst;
  h.packet_id = packet_id;
  h.send_time_ns = 42;
  return h;
}

TEST(SubnetBroadcast, IsTheAddressWithEveryHostBitSet) {
  EXPECT_EQ(subnet_broadcast("10.77.0.1", "255.255.255.0"), "10.77.0.255");
  EXPECT_EQ(subnet_broadcast("192.168.1.20", "255.255.0.0"), "192.168.255.255");
  EXPECT_EQ(subnet_broadcast("127.0.0.1", "255.0.0.0"), "127.255.255.255");
}

TEST(UdpNcu, HellosTeachAddressesThenUnicastAndBroadcastArrive) {
  const uint16_t port = free_port();
  UdpNcu a(options(1, "127.0.0.1", port));
  UdpNcu b(options(2, "127.0.0.2", port));
  EXPECT_EQ(a.broadcast_address(), "127.255.255.255");
  EXPECT_EQ(b.local_address(), "127.0.0.2:" + std::to_string(port));

  // before any hello, MAV 1 does not know where MAV 2 is
  EXPECT_EQ(a.send(data_to(1, 2, 1), bytes("early")), UdpNcu::SendResult::NoRoute);
  EXPECT_EQ(a.stats().no_route, 1u);

  b.send_hello(1000);
  Inbox at_a;
  ASSERT_TRUE(receive_until(a, at_a, [&] { return !at_a.discoveries.empty(); }));
  EXPECT_EQ(at_a.discoveries[0].id, 2);
  EXPECT_EQ(at_a.discoveries[0].address.text(), "127.0.0.2:" + std::to_string(port));
  EXPECT_EQ(at_a.discoveries[0].what, PeerTable::Learned::New);
  EXPECT_TRUE(at_a.data.empty());  // hellos are the NCU's own business, never a mission's packet
  EXPECT_EQ(a.stats().hellos_received, 1u);

  ASSERT_EQ(a.send(data_to(1, 2, 2), bytes("hello")), UdpNcu::SendResult::Sent);
  Inbox at_b;
  ASSERT_TRUE(receive_until(b, at_b, [&] { return !at_b.data.empty(); }));
  EXPECT_EQ(at_b.data[0].header.src, 1);
  EXPECT_EQ(at_b.data[0].header.packet_id, 2u);
  EXPECT_EQ(at_b.data[0].header.send_time_ns, 42);
  EXPECT_EQ(at_b.data[0].payload, bytes("hello"));
  // a data packet teaches its sender's address too
  ASSERT_EQ(at_b.discoveries.size(), 1u);
  EXPECT_EQ(at_b.discoveries[0].id, 1);

  ASSERT_EQ(b.send(data_to(2, kBroadcastId, 1), bytes("all")), UdpNcu::SendResult::Sent);
  at_a.data.clear();
  ASSERT_TRUE(receive_until(a, at_a, [&] { return !at_a.data.empty(); }));
  EXPECT_EQ(at_a.data[0].header.dst, kBroadcastId);
  EXPECT_EQ(at_a.data[0].payload, bytes("all"));
  // b hears its own broadcast come back and ignores it
  ASSERT_TRUE(receive_until(b, at_b, [&] { return b.stats().own_echoes >= 1; }));
  EXPECT_EQ(at_b.data.size(), 1u);
}

TEST(UdpNcu, ConfiguredPeersNeedNoHello) {
  const uint16_t port = free_port();
  UdpNcu::Options oa = options(1, "127.0.0.1", port);
  oa.peers.push_back({2, PeerAddress{"127.0.0.2", port}});
  UdpNcu a(oa);
  UdpNcu b(options(2, "127.0.0.2", port));
  ASSERT_EQ(a.send(data_to(1, 2, 7), bytes("direct")), UdpNcu::SendResult::Sent);
  Inbox at_b;
  ASSERT_TRUE(receive_until(b, at_b, [&] { return !at_b.data.empty(); }));
  EXPECT_EQ(at_b.data[0].payload, bytes("direct"));
  EXPECT_TRUE(a.peers().entries().at(2).is_static);
}

TEST(UdpNcu, CountsAndDropsMalformedAndMisaddressedDatagrams) {
  const uint16_t port = free_port();
  UdpNcu a(options(1, "127.0.0.1", port));
  asio::io_context io;
  udp::socket raw(io, udp::endpoint(asio::ip::make_address("127.0.0.3"), 0));
  const udp::endpoint to_a(asio::ip::make_address("127.0.0.1"), port);
  raw.send_to(asio::buffer(std::string("not an NCU datagram at all, but long enough")), to_a);
  raw.send_to(asio::buffer(std::string("short")), to_a);
  raw.send_to(asio::buffer(io::encode_ncu(data_to(5, 7, 1), bytes("for MAV 7"))), to_a);
  raw.send_to(asio::buffer(io::encode_ncu(data_to(5, 1, 2), bytes("for me"))), to_a);
  Inbox in;
  ASSERT_TRUE(receive_until(a, in, [&] { return !in.data.empty(); }));
  EXPECT_EQ(a.stats().malformed, 2u);
  EXPECT_EQ(a.stats().last_malformed.rfind("short datagram: 5 bytes", 0), 0u) << a.stats().last_malformed;
  EXPECT_NE(a.stats().last_malformed.find("from 127.0.0.3:"), std::string::npos);
  EXPECT_EQ(a.stats().wrong_destination, 1u);
  ASSERT_EQ(in.data.size(), 1u);
  EXPECT_EQ(in.data[0].payload, bytes("for me"));
}

TEST(UdpNcu, AnAddressThatCannotBeBoundIsAConfigError) {
  const uint16_t port = free_port();
  UdpNcu first(options(1, "127.0.0.1", port));
  try {
    UdpNcu second(options(2, "127.0.0.1", port));  // the unicast address is one agent's alone
    FAIL() << "bound twice";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--net udp:127.0.0.1:" + std::to_string(port) + ": cannot bind"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(UdpNcu(options(1, "198.51.100.254", port)), ConfigError);  // TEST-NET-2: no interface holds it
}

}  // namespace
}  // namespace skyweave::companion
