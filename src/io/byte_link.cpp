#include "skyweave/io/byte_link.hpp"

#include <algorithm>
#include <array>
#include <asio.hpp>
#include <charconv>
#include <deque>
#include <optional>

#include "skyweave/core/settings.hpp"

namespace skyweave::io {
namespace {

using asio::ip::tcp;
using asio::ip::udp;
using Clock = std::chrono::steady_clock;

constexpr const char* kExpected = "expected tcp:HOST:PORT, udp:HOST:PORT, udpin:ADDR:PORT or serial:DEVICE:BAUD";
// A TCP connect to a host that does not answer would otherwise wait for the kernel's SYN retries (minutes).
constexpr std::chrono::seconds kConnectTimeout{5};

[[noreturn]] void bad_endpoint(const std::string& where, const std::string& text, const std::string& why) {
  throw ConfigError(where + ": '" + text + "': " + why + "; " + kExpected);
}

/// A decimal number in [lo, hi], or nullopt.
std::optional<unsigned long> parse_number(const std::string& s, unsigned long lo, unsigned long hi) {
  unsigned long v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || v < lo || v > hi) return std::nullopt;
  return v;
}

/// "[::1]" -> "::1": IPv6 addresses are bracketed so their colons are not taken for the port separator.
std::string strip_brackets(const std::string& host) {
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') return host.substr(1, host.size() - 2);
  return host;
}

}  // namespace

Endpoint parse_endpoint(const std::string& text, const std::string& where) {
  Endpoint e;
  e.text = text;
  const auto colon = text.find(':');
  if (colon == std::string::npos) bad_endpoint(where, text, "no link type");
  const std::string kind = text.substr(0, colon);
  const std::string rest = text.substr(colon + 1);
  const auto last = rest.rfind(':');
  if (kind == "serial") {
    e.kind = Endpoint::Kind::Serial;
    if (last == std::string::npos || last == 0) bad_endpoint(where, text, "expected a device and a baud rate");
    e.device = rest.substr(0, last);
    const auto baud = parse_number(rest.substr(last + 1), 50, 20000000);
    if (!baud) bad_endpoint(where, text, "baud rate '" + rest.substr(last + 1) + "' is not a number in 50..20000000");
    e.baud = static_cast<unsigned>(*baud);
    return e;
  }
  if (kind == "tcp") {
    e.kind = Endpoint::Kind::Tcp;
  } else if (kind == "udp") {
    e.kind = Endpoint::Kind::Udp;
  } else if (kind == "udpin") {
    e.kind = Endpoint::Kind::UdpIn;
  } else {
    bad_endpoint(where, text, "unknown link type '" + kind + "'");
  }
  if (last == std::string::npos) bad_endpoint(where, text, "no port");
  e.host = strip_brackets(rest.substr(0, last));
  if (e.host.empty()) bad_endpoint(where, text, "no host");
  const auto port = parse_number(rest.substr(last + 1), 1, 65535);
  if (!port) bad_endpoint(where, text, "port '" + rest.substr(last + 1) + "' is not a number in 1..65535");
  e.port = static_cast<uint16_t>(*port);
  return e;
}

struct ByteLink::Impl {
  enum class State { Down, Connecting, Up };

  Impl(Endpoint e, Options o) : ep(std::move(e)), opt(o) {}

  // io first: destroyed last, after the sockets that use its services
  asio::io_context io;
  Endpoint ep;
  Options opt;
  std::optional<tcp::socket> tcp_sock;
  std::optional<udp::socket> udp_sock;
  std::optional<asio::serial_port> serial;
  std::optional<tcp::resolver> tcp_resolver;
  std::optional<udp::resolver> udp_resolver;
  State state = State::Down;
  uint64_t generation = 0;  // bumped on close: completions of an earlier socket are ignored
  Clock::time_point now{};
  Clock::time_point next_attempt = Clock::time_point::min();
  Clock::time_point attempt_started{};
  // udp kinds: "connected" means hearing bytes
  bool hearing = false;
  Clock::time_point last_rx{};
  udp::endpoint udp_target;  // udp: where we send; udpin: whoever sent last
  uint64_t ignored_datagrams = 0;  // udpin: from senders Options::adopt_sender refused
  bool have_target = false;
  udp::endpoint rx_from;
  std::array<uint8_t, 4096> rx_buf{};
  std::vector<uint8_t> received;
  // stream kinds: one byte queue, one async_write at a time; udp kinds: one datagram per write()
  std::vector<uint8_t> pending;
  std::vector<uint8_t> in_flight;
  bool writing = false;
  std::deque<std::vector<uint8_t>> datagrams;
  size_t datagram_bytes = 0;
  std::vector<LinkEvent> events;
  uint64_t dropped = 0;

  bool is_udp() const { return ep.kind == Endpoint::Kind::Udp || ep.kind == Endpoint::Kind::UdpIn; }

  bool connected() const { return is_udp() ? (state == State::Up && hearing) : state == State::Up; }

  void event(LinkEvent::Kind k, std::string detail) { events.push_back(LinkEvent{k, std::move(detail)}); }

  // ---- opening -------------------------------------------------------------------------------------------
  void start_attempt() {
    attempt_started = now;
    state = State::Connecting;
    switch (ep.kind) {
      case Endpoint::Kind::Tcp: return start_tcp();
      case Endpoint::Kind::Udp:
      case Endpoint::Kind::UdpIn: return start_udp();
      case Endpoint::Kind::Serial: return open_serial();
    }
  }

  void attempt_failed() {
    close_all();
    next_attempt = now + opt.retry;
  }

  void start_tcp() {
    const uint64_t gen = generation;
    asio::error_code ec;
    const auto address = asio::ip::make_address(ep.host, ec);
    if (!ec) return connect_tcp(gen, {tcp::endpoint(address, ep.port)});
    // a name: resolve without blocking (asio resolves on its own internal thread)
    tcp_resolver.emplace(io);
    tcp_resolver->async_resolve(ep.host, std::to_string(ep.port),
                                [this, gen](const asio::error_code& rec, const tcp::resolver::results_type& results) {
                                  if (gen != generation) return;
                                  if (rec || results.empty()) return attempt_failed();
                                  std::vector<tcp::endpoint> eps;
                                  for (const auto& r : results) eps.push_back(r.endpoint());
                                  connect_tcp(gen, eps);
                                });
  }

  void connect_tcp(uint64_t gen, std::vector<tcp::endpoint> eps) {
    tcp_sock.emplace(io);
    asio::async_connect(*tcp_sock, eps, [this, gen](const asio::error_code& ec, const tcp::endpoint&) {
      if (gen != generation) return;
      if (ec) return attempt_failed();
      asio::error_code ignored;
      tcp_sock->set_option(tcp::no_delay(true), ignored);  // MAVLink frames are small and latency matters
      up("connected to " + ep.text);
      read_stream(*tcp_sock);
    });
  }

  void open_serial() {
    serial.emplace(io);
    asio::error_code ec;
    serial->open(ep.device, ec);
    if (!ec) serial->set_option(asio::serial_port::baud_rate(ep.baud), ec);
    if (!ec) serial->set_option(asio::serial_port::character_size(8), ec);
    if (!ec) serial->set_option(asio::serial_port::parity(asio::serial_port::parity::none), ec);
    if (!ec) serial->set_option(asio::serial_port::stop_bits(asio::serial_port::stop_bits::one), ec);
    if (!ec) serial->set_option(asio::serial_port::flow_control(asio::serial_port::flow_control::none), ec);
    if (ec) return attempt_failed();
    up("connected to " + ep.text);
    read_stream(*serial);
  }

  void start_udp() {
    const uint64_t gen = generation;
    asio::error_code ec;
    const auto address = asio::ip::make_address(ep.host, ec);
    if (!ec) return open_udp(udp::endpoint(address, ep.port));
    udp_resolver.emplace(io);
    udp_resolver->async_resolve(ep.host, std::to_string(ep.port),
                                [this, gen](const asio::error_code& rec, const udp::resolver::results_type& results) {
                                  if (gen != generation) return;
                                  if (rec || results.empty()) return attempt_failed();
                                  open_udp(results.begin()->endpoint());
                                });
  }

  void open_udp(const udp::endpoint& where) {
    asio::error_code ec;
    udp_sock.emplace(io);
    udp_sock->open(where.protocol(), ec);
    if (!ec && ep.kind == Endpoint::Kind::UdpIn) {
      udp_sock->set_option(udp::socket::reuse_address(true), ec);
      if (!ec) udp_sock->bind(where, ec);
    } else if (!ec) {
      udp_sock->bind(udp::endpoint(where.protocol(), 0), ec);
      udp_target = where;
      have_target = true;
    }
    if (!ec) udp_sock->non_blocking(true, ec);
    if (ec) return attempt_failed();
    state = State::Up;  // the socket is open; connected() waits for bytes
    last_rx = now;
    read_udp();
  }

  void up(std::string detail) {
    state = State::Up;
    event(LinkEvent::Kind::Connected, std::move(detail));
    start_write();
  }

  // ---- closing -------------------------------------------------------------------------------------------
  void close_all() {
    ++generation;
    asio::error_code ignored;
    if (tcp_sock) tcp_sock->close(ignored);
    if (udp_sock) udp_sock->close(ignored);
    if (serial) serial->close(ignored);
    if (tcp_resolver) tcp_resolver->cancel();
    if (udp_resolver) udp_resolver->cancel();
    tcp_sock.reset();
    udp_sock.reset();
    serial.reset();
    state = State::Down;
    hearing = false;
    writing = false;
    dropped += pending.size() + in_flight.size();
    pending.clear();
    in_flight.clear();
  }

  void lost(const std::string& why) {
    const bool was_connected = connected();
    close_all();
    next_attempt = now + opt.retry;
    if (was_connected) event(LinkEvent::Kind::Lost, "lost: " + why);
  }

  // ---- reading -------------------------------------------------------------------------------------------
  template <typename Stream>
  void read_stream(Stream& s) {
    const uint64_t gen = generation;
    s.async_read_some(asio::buffer(rx_buf), [this, gen, &s](const asio::error_code& ec, size_t n) {
      if (gen != generation) return;
      if (ec) return lost(ec == asio::error::eof ? std::string("closed by the other end") : ec.message());
      received.insert(received.end(), rx_buf.begin(), rx_buf.begin() + static_cast<std::ptrdiff_t>(n));
      read_stream(s);
    });
  }

  void read_udp() {
    const uint64_t gen = generation;
    udp_sock->async_receive_from(asio::buffer(rx_buf), rx_from, [this, gen](const asio::error_code& ec, size_t n) {
      if (gen != generation) return;
      if (!ec) {
        if (n > 0) heard(n);
        return read_udp();
      }
      // an ICMP "port unreachable" surfaces here as an error on Linux: the far end is not there yet, keep listening
      if (ec == asio::error::connection_refused || ec == asio::error::connection_reset ||
          ec == asio::error::host_unreachable || ec == asio::error::network_unreachable)
        return read_udp();
      lost(ec.message());
    });
  }

  void heard(size_t n) {
    const std::span<const uint8_t> datagram(rx_buf.data(), n);
    if (ep.kind == Endpoint::Kind::UdpIn && (!have_target || rx_from != udp_target) && opt.adopt_sender &&
        !opt.adopt_sender(datagram)) {
      ++ignored_datagrams;  // not from the peer we answer, and not one we would follow: dropped
      return;
    }
    received.insert(received.end(), datagram.begin(), datagram.end());
    last_rx = now;
    if (ep.kind == Endpoint::Kind::UdpIn) {
      udp_target = rx_from;  // answer whoever sent last, as ArduPilot's udpin does
      have_target = true;
    }
    if (!hearing) {
      hearing = true;
      event(LinkEvent::Kind::Connected, "connected to " + ep.text + " (bytes from " + rx_from.address().to_string() +
                                            ":" + std::to_string(rx_from.port()) + ")");
    }
  }

  void check_silence() {
    if (!is_udp() || !hearing || now - last_rx <= opt.udp_silence) return;
    hearing = false;
    event(LinkEvent::Kind::Lost, "lost: no bytes for " +
                                     std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(opt.udp_silence).count()) +
                                     " ms");
  }

  // ---- writing -------------------------------------------------------------------------------------------
  void queue(std::span<const uint8_t> bytes) {
    if (is_udp()) return queue_datagram(bytes);
    if (state != State::Up) {
      dropped += bytes.size();
      return;
    }
    pending.insert(pending.end(), bytes.begin(), bytes.end());
    if (pending.size() > opt.max_queued_bytes) {
      const size_t excess = pending.size() - opt.max_queued_bytes;
      pending.erase(pending.begin(), pending.begin() + static_cast<std::ptrdiff_t>(excess));
      dropped += excess;
    }
  }

  void queue_datagram(std::span<const uint8_t> bytes) {
    if (state != State::Up || !have_target || bytes.size() > opt.max_queued_bytes) {
      dropped += bytes.size();
      return;
    }
    datagrams.emplace_back(bytes.begin(), bytes.end());
    datagram_bytes += bytes.size();
    while (datagram_bytes > opt.max_queued_bytes) {
      datagram_bytes -= datagrams.front().size();
      dropped += datagrams.front().size();
      datagrams.pop_front();
    }
  }

  void start_write() {
    if (writing || pending.empty() || state != State::Up) return;
    in_flight.swap(pending);
    pending.clear();
    writing = true;
    const uint64_t gen = generation;
    auto done = [this, gen](const asio::error_code& ec, size_t) {
      if (gen != generation) return;
      writing = false;
      in_flight.clear();
      if (ec) return lost(ec.message());
      start_write();
    };
    if (tcp_sock) {
      asio::async_write(*tcp_sock, asio::buffer(in_flight), done);
    } else if (serial) {
      asio::async_write(*serial, asio::buffer(in_flight), done);
    }
  }

  void send_datagrams() {
    while (udp_sock && !datagrams.empty()) {
      asio::error_code ec;
      udp_sock->send_to(asio::buffer(datagrams.front()), udp_target, 0, ec);
      if (ec == asio::error::would_block || ec == asio::error::try_again) return;  // the next poll tries again
      // other errors (no route yet, ICMP refusals) lose this datagram only: UDP promises nothing more
      if (ec) dropped += datagrams.front().size();
      datagram_bytes -= datagrams.front().size();
      datagrams.pop_front();
    }
  }

  void run_ready() {
    io.restart();
    io.poll();
  }

  void poll(Clock::time_point t) {
    now = t;
    run_ready();
    check_silence();
    if (state == State::Down && now >= next_attempt) start_attempt();
    if (state == State::Connecting && now - attempt_started > kConnectTimeout) attempt_failed();
    if (is_udp()) {
      send_datagrams();
    } else {
      start_write();
    }
    run_ready();
  }

  int native_handle() {
    if (tcp_sock && tcp_sock->is_open()) return tcp_sock->native_handle();
    if (udp_sock && udp_sock->is_open()) return udp_sock->native_handle();
    if (serial && serial->is_open()) return serial->native_handle();
    return -1;
  }
};

ByteLink::ByteLink(Endpoint endpoint) : ByteLink(std::move(endpoint), Options{}) {}
ByteLink::ByteLink(Endpoint endpoint, Options options)
    : impl_(std::make_unique<Impl>(std::move(endpoint), options)) {}
ByteLink::~ByteLink() = default;

void ByteLink::poll(std::chrono::steady_clock::time_point now) { impl_->poll(now); }

void ByteLink::take_received(std::vector<uint8_t>& out) {
  out.insert(out.end(), impl_->received.begin(), impl_->received.end());
  impl_->received.clear();
}

void ByteLink::write(std::span<const uint8_t> bytes) { impl_->queue(bytes); }
bool ByteLink::connected() const { return impl_->connected(); }

std::vector<LinkEvent> ByteLink::take_events() {
  std::vector<LinkEvent> out;
  out.swap(impl_->events);
  return out;
}

uint64_t ByteLink::dropped_bytes() const { return impl_->dropped; }
uint64_t ByteLink::ignored_datagrams() const { return impl_->ignored_datagrams; }
const Endpoint& ByteLink::endpoint() const { return impl_->ep; }
int ByteLink::native_handle() const { return impl_->native_handle(); }

}  // namespace skyweave::io
