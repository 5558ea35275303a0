// ByteLink over loopback: a TCP acceptor that goes away and comes back, UDP in both directions, and the endpoint
// parser's errors. The far ends are plain asio sockets driven by the test; every wait is bounded in wall time.
#include "skyweave/io/byte_link.hpp"

#include <gtest/gtest.h>

#include <asio.hpp>
#include <functional>
#include <thread>

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include "skyweave/core/settings.hpp"

namespace skyweave::io {
namespace {

using asio::ip::tcp;
using asio::ip::udp;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr auto kWallLimit = 10s;  // loopback needs milliseconds; only a hang gets here

/// Polls `link` (and `also`) every millisecond until `done` or the wall limit; true when done.
bool poll_until(ByteLink& link, const std::function<bool()>& done, const std::function<void()>& also = {}) {
  const auto limit = Clock::now() + kWallLimit;
  while (Clock::now() < limit) {
    link.poll(Clock::now());
    if (also) also();
    if (done()) return true;
    std::this_thread::sleep_for(1ms);
  }
  return false;
}

std::vector<uint8_t> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }
std::string text_of(const std::vector<uint8_t>& b) { return {b.begin(), b.end()}; }

Endpoint loopback(Endpoint::Kind kind, uint16_t port) {
  const char* names[] = {"tcp", "udp", "udpin", "serial"};
  return parse_endpoint(std::string(names[static_cast<int>(kind)]) + ":127.0.0.1:" + std::to_string(port), "test");
}

/// The far end of a TCP link: accepts without blocking, reads what arrived.
class TcpPeer {
 public:
  explicit TcpPeer(uint16_t port = 0) { listen(port); }
  void listen(uint16_t port) {
    acceptor_.emplace(io_);
    const tcp::endpoint ep(asio::ip::make_address("127.0.0.1"), port);
    acceptor_->open(ep.protocol());
    acceptor_->set_option(tcp::acceptor::reuse_address(true));
    acceptor_->bind(ep);
    acceptor_->listen();
    acceptor_->non_blocking(true);
  }
  void stop_listening() { acceptor_.reset(); }
  uint16_t port() const { return acceptor_->local_endpoint().port(); }
  /// Accepts one pending connection if there is one.
  bool accept() {
    if (!acceptor_) return false;
    asio::error_code ec;
    tcp::socket s(io_);
    acceptor_->accept(s, ec);
    if (ec) return false;
    s.non_blocking(true);
    client_.emplace(std::move(s));
    return true;
  }
  bool has_client() const { return client_.has_value(); }
  void drop_client() { client_.reset(); }
  void send(const std::string& text) { asio::write(*client_, asio::buffer(text)); }
  /// Everything readable now, appended to received().
  void read() {
    if (!client_) return;
    std::array<uint8_t, 1024> buf{};
    for (;;) {
      asio::error_code ec;
      const size_t n = client_->read_some(asio::buffer(buf), ec);
      if (ec) return;
      received_.insert(received_.end(), buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n));
    }
  }
  std::string received() const { return text_of(received_); }

 private:
  asio::io_context io_;
  std::optional<tcp::acceptor> acceptor_;
  std::optional<tcp::socket> client_;
  std::vector<uint8_t> received_;
};

/// A plain UDP socket on 127.0.0.1 that the test reads without blocking.
class UdpPeer {
 public:
  UdpPeer() : socket_(io_, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0)) { socket_.non_blocking(true); }
  uint16_t port() const { return socket_.local_endpoint().port(); }
  std::optional<std::string> receive() {
    std::array<uint8_t, 2048> buf{};
    asio::error_code ec;
    const size_t n = socket_.receive_from(asio::buffer(buf), from_, 0, ec);
    if (ec) return std::nullopt;
    return std::string(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n));
  }
  void send_to(const std::string& text, uint16_t port) {
    socket_.send_to(asio::buffer(text), udp::endpoint(asio::ip::make_address("127.0.0.1"), port));
  }
  void reply(const std::string& text) { socket_.send_to(asio::buffer(text), from_); }

 private:
  asio::io_context io_;
  udp::socket socket_;
  udp::endpoint from_;
};

std::string expect_config_error(const std::string& text) {
  try {
    (void)parse_endpoint(text, "--fc");
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << text;
  return {};
}

TEST(ParseEndpoint, ReadsEveryKind) {
  const Endpoint t = parse_endpoint("tcp:10.0.0.2:5760", "--fc");
  EXPECT_EQ(t.kind, Endpoint::Kind::Tcp);
  EXPECT_EQ(t.host, "10.0.0.2");
  EXPECT_EQ(t.port, 5760);
  EXPECT_EQ(t.text, "tcp:10.0.0.2:5760");
  const Endpoint u = parse_endpoint("udp:localhost:14550", "--fc");
  EXPECT_EQ(u.kind, Endpoint::Kind::Udp);
  EXPECT_EQ(u.host, "localhost");
  EXPECT_EQ(u.port, 14550);
  const Endpoint i = parse_endpoint("udpin:0.0.0.0:14551", "--fc");
  EXPECT_EQ(i.kind, Endpoint::Kind::UdpIn);
  EXPECT_EQ(i.host, "0.0.0.0");
  const Endpoint v6 = parse_endpoint("tcp:[::1]:5760", "--fc");
  EXPECT_EQ(v6.host, "::1");
  const Endpoint s = parse_endpoint("serial:/dev/ttyACM0:115200", "--fc");
  EXPECT_EQ(s.kind, Endpoint::Kind::Serial);
  EXPECT_EQ(s.device, "/dev/ttyACM0");
  EXPECT_EQ(s.baud, 115200u);
}

TEST(ParseEndpoint, NamesTheOptionAndTheProblem) {
  const std::string expected = "expected tcp:HOST:PORT, udp:HOST:PORT, udpin:ADDR:PORT or serial:DEVICE:BAUD";
  struct Case {
    const char* text;
    const char* why;
  };
  for (const Case& c : {Case{"5760", "no link type"}, Case{"ftp:host:21", "unknown link type 'ftp'"},
                        Case{"tcp:localhost", "no port"}, Case{"tcp::5760", "no host"},
                        Case{"tcp:localhost:0", "port '0' is not a number in 1..65535"},
                        Case{"udp:localhost:65536", "port '65536'"}, Case{"udpin:0.0.0.0:x1", "port 'x1'"},
                        Case{"serial:/dev/ttyACM0", "expected a device and a baud rate"},
                        Case{"serial:/dev/ttyACM0:fast", "baud rate 'fast'"}}) {
    const std::string msg = expect_config_error(c.text);
    EXPECT_EQ(msg.rfind(std::string("--fc: '") + c.text + "': ", 0), 0u) << msg;
    EXPECT_NE(msg.find(c.why), std::string::npos) << msg;
    EXPECT_NE(msg.find(expected), std::string::npos) << msg;
  }
}

TEST(ByteLinkTcp, WaitsForTheServerThenExchangesBytes) {
  // a port nobody listens on yet: the first attempts are refused, the link keeps retrying
  uint16_t port = 0;
  {
    TcpPeer probe;
    port = probe.port();
  }
  ByteLink link(loopback(Endpoint::Kind::Tcp, port), ByteLink::Options{.retry = 20ms});
  for (int i = 0; i < 20; ++i) {
    link.poll(Clock::now());
    std::this_thread::sleep_for(2ms);
  }
  EXPECT_FALSE(link.connected());
  EXPECT_TRUE(link.take_events().empty());
  link.write(bytes_of("lost"));  // nobody to send to: dropped, counted
  EXPECT_EQ(link.dropped_bytes(), 4u);

  TcpPeer server(port);
  ASSERT_TRUE(poll_until(link, [&] { return server.has_client() && link.connected(); }, [&] { server.accept(); }));
  const auto events = link.take_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, LinkEvent::Kind::Connected);
  EXPECT_EQ(events[0].detail, "connected to tcp:127.0.0.1:" + std::to_string(port));
  EXPECT_GE(link.native_handle(), 0);

  link.write(bytes_of("ping"));
  ASSERT_TRUE(poll_until(link, [&] { return server.received() == "ping"; }, [&] { server.read(); }));
  server.send("pong");
  std::vector<uint8_t> got;
  ASSERT_TRUE(poll_until(link, [&] {
    link.take_received(got);
    return text_of(got) == "pong";
  }));
}

TEST(ByteLinkTcp, ReportsTheLossAndReconnects) {
  TcpPeer server;
  ByteLink link(loopback(Endpoint::Kind::Tcp, server.port()), ByteLink::Options{.retry = 20ms});
  ASSERT_TRUE(poll_until(link, [&] { return link.connected() && server.has_client(); }, [&] { server.accept(); }));
  (void)link.take_events();

  // the flight controller goes away and stops accepting
  server.drop_client();
  server.stop_listening();
  ASSERT_TRUE(poll_until(link, [&] { return !link.connected(); }));
  auto events = link.take_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, LinkEvent::Kind::Lost);
  EXPECT_EQ(events[0].detail.rfind("lost: ", 0), 0u) << events[0].detail;
  for (int i = 0; i < 10; ++i) {  // refused attempts while it is away: no more events
    link.poll(Clock::now());
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_TRUE(link.take_events().empty());

  // it comes back on the same port: the link finds it by itself
  const uint16_t port = static_cast<uint16_t>(link.endpoint().port);
  server.listen(port);
  ASSERT_TRUE(poll_until(link, [&] { return link.connected() && server.has_client(); }, [&] { server.accept(); }));
  events = link.take_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, LinkEvent::Kind::Connected);
  link.write(bytes_of("again"));
  ASSERT_TRUE(poll_until(link, [&] { return server.received() == "again"; }, [&] { server.read(); }));
}

TEST(ByteLinkTcp, DropsTheOldestBytesBeyondTheQueueLimit) {
  TcpPeer server;
  ByteLink link(loopback(Endpoint::Kind::Tcp, server.port()), ByteLink::Options{.max_queued_bytes = 10});
  ASSERT_TRUE(poll_until(link, [&] { return link.connected() && server.has_client(); }, [&] { server.accept(); }));
  link.write(bytes_of("01234567"));
  link.write(bytes_of("89abcdef"));  // 16 queued, limit 10: "012345" goes
  EXPECT_EQ(link.dropped_bytes(), 6u);
  ASSERT_TRUE(poll_until(link, [&] { return server.received().size() >= 10; }, [&] { server.read(); }));
  EXPECT_EQ(server.received(), "6789abcdef");
}

TEST(ByteLinkUdp, SendsFirstThenHearsTheRepliesAndNoticesSilence) {
  UdpPeer fc;
  ByteLink link(loopback(Endpoint::Kind::Udp, fc.port()), ByteLink::Options{.udp_silence = 200ms});
  link.poll(Clock::now());
  EXPECT_FALSE(link.connected());
  link.write(bytes_of("frame-1"));  // one write, one datagram
  link.write(bytes_of("frame-2"));
  std::vector<std::string> at_fc;
  ASSERT_TRUE(poll_until(link, [&] { return at_fc.size() == 2; }, [&] {
    if (auto d = fc.receive()) at_fc.push_back(*d);
  }));
  EXPECT_EQ(at_fc, (std::vector<std::string>{"frame-1", "frame-2"}));
  fc.reply("heartbeat");
  std::vector<uint8_t> got;
  ASSERT_TRUE(poll_until(link, [&] {
    link.take_received(got);
    return link.connected() && text_of(got) == "heartbeat";
  }));
  auto events = link.take_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, LinkEvent::Kind::Connected);
  // silence longer than udp_silence (the link's notion of time is what poll() is given)
  link.poll(Clock::now() + 1s);
  EXPECT_FALSE(link.connected());
  events = link.take_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, LinkEvent::Kind::Lost);
  EXPECT_EQ(events[0].detail, "lost: no bytes for 200 ms");
}

TEST(ByteLinkUdpIn, AnswersWhoeverSentLast) {
  uint16_t port = 0;
  {
    UdpPeer probe;  // a free UDP port for the link to bind
    port = probe.port();
  }
  ByteLink link(loopback(Endpoint::Kind::UdpIn, port));
  link.poll(Clock::now());
  link.write(bytes_of("nobody"));  // nobody has spoken yet: nowhere to send
  EXPECT_EQ(link.dropped_bytes(), 6u);
  UdpPeer fc;
  fc.send_to("hello", port);
  std::vector<uint8_t> got;
  ASSERT_TRUE(poll_until(link, [&] {
    link.take_received(got);
    return link.connected() && text_of(got) == "hello";
  }));
  link.write(bytes_of("reply"));
  std::optional<std::string> at_fc;
  ASSERT_TRUE(poll_until(link, [&] { return at_fc.has_value(); }, [&] {
    if (!at_fc) at_fc = fc.receive();
  }));
  EXPECT_EQ(*at_fc, "reply");
}

TEST(ByteLinkUdpIn, FollowsOnlySendersItsOwnerAccepts) {
  uint16_t port = 0;
  {
    UdpPeer probe;
    port = probe.port();
  }
  ByteLink::Options o;
  o.adopt_sender = [](std::span<const uint8_t> d) { return text_of(std::vector<uint8_t>(d.begin(), d.end())).rfind("fc:", 0) == 0; };
  ByteLink link(loopback(Endpoint::Kind::UdpIn, port), o);
  link.poll(Clock::now());  // bound from here on
  UdpPeer fc, stranger;
  stranger.send_to("garbage", port);  // refused: never heard, never answered
  fc.send_to("fc:hello", port);
  std::string all;  // everything the link let through
  const auto heard = [&](const char* what) {
    std::vector<uint8_t> got;
    link.take_received(got);
    all += text_of(got);
    return all.find(what) != std::string::npos;
  };
  ASSERT_TRUE(poll_until(link, [&] { return heard("fc:hello"); }));
  stranger.send_to("more garbage", port);  // not the peer, refused: the replies stay with the flight controller
  fc.send_to("then", port);                // the adopted peer's datagrams pass whatever they hold
  ASSERT_TRUE(poll_until(link, [&] { return heard("then"); }));
  EXPECT_EQ(all.find("garbage"), std::string::npos) << all;
  EXPECT_EQ(link.ignored_datagrams(), 2u);
  link.write(bytes_of("reply"));
  std::optional<std::string> at_fc;
  ASSERT_TRUE(poll_until(link, [&] { return at_fc.has_value(); }, [&] {
    if (!at_fc) at_fc = fc.receive();
  }));
  EXPECT_EQ(*at_fc, "reply");
  EXPECT_FALSE(stranger.receive().has_value());
}

TEST(ByteLinkSerial, RetriesAMissingDeviceWithoutEvents) {
  ByteLink link(parse_endpoint("serial:/nonexistent/ttyACM9:57600", "--fc"), ByteLink::Options{.retry = 1ms});
  for (int i = 0; i < 5; ++i) {
    link.poll(Clock::now());
    std::this_thread::sleep_for(2ms);
  }
  EXPECT_FALSE(link.connected());
  EXPECT_EQ(link.native_handle(), -1);
  EXPECT_TRUE(link.take_events().empty());
}

TEST(ByteLinkSerial, ExchangesBytesOverAPseudoTerminal) {
  // a pseudo-terminal is a real tty: the link opens its slave side as it would /dev/ttyACM0
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(grantpt(master), 0);
  ASSERT_EQ(unlockpt(master), 0);
  ASSERT_EQ(fcntl(master, F_SETFL, O_NONBLOCK), 0);
  const std::string device = ptsname(master);
  ByteLink link(parse_endpoint("serial:" + device + ":115200", "--fc"));
  ASSERT_TRUE(poll_until(link, [&] { return link.connected(); }));
  EXPECT_EQ(link.take_events().at(0).detail, "connected to serial:" + device + ":115200");
  ASSERT_EQ(::write(master, "\xfd\x09", 2), 2);
  std::vector<uint8_t> got;
  ASSERT_TRUE(poll_until(link, [&] {
    link.take_received(got);
    return got.size() == 2;
  }));
  EXPECT_EQ(got, (std::vector<uint8_t>{0xfd, 0x09}));
  link.write(bytes_of("out"));
  link.poll(Clock::now());
  std::string at_master;
  ASSERT_TRUE(poll_until(link, [&] {
    char buf[16];
    const ssize_t n = ::read(master, buf, sizeof buf);
    if (n > 0) at_master.append(buf, static_cast<size_t>(n));
    return at_master == "out";
  }));
  ::close(master);
}

}  // namespace
}  // namespace skyweave::io
