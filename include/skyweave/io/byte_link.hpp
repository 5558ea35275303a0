#pragma once
// A non-blocking MAVLink byte stream to a flight controller (or any MAVLink peer) over TCP, UDP or a serial port,
// polled from one thread: `skyweave agent --fc ...` and the emulator's external flight controllers use it. Nothing
// here ever blocks: connecting, reading and writing happen in poll(), which only does what is ready (asio's
// io_context::poll), so the caller's loop keeps its own timing. Endpoint texts follow MAVProxy's and ArduPilot
// SITL's conventions (tcp:HOST:PORT, udp:HOST:PORT, udpin:ADDR:PORT, a serial device with its baud rate).
#include <chrono>
#include <functional>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace skyweave::io {

/// "tcp:HOST:PORT" (client; reconnects), "udp:HOST:PORT" (sends there from an ephemeral port, reads the replies),
/// "udpin:ADDR:PORT" (binds there; answers whoever sent last), "serial:DEVICE:BAUD" (asio::serial_port, 8N1).
struct Endpoint {
  enum class Kind { Tcp, Udp, UdpIn, Serial };
  Kind kind = Kind::Tcp;
  std::string host;       // tcp/udp/udpin
  uint16_t port = 0;
  std::string device;     // serial
  unsigned baud = 0;
  std::string text;       // as the user wrote it
};

/// Throws ConfigError("<where>: <why>; expected tcp:HOST:PORT, udp:HOST:PORT, udpin:ADDR:PORT or serial:DEVICE:BAUD").
Endpoint parse_endpoint(const std::string& text, const std::string& where);

struct LinkEvent {
  enum class Kind { Connected, Lost };
  Kind kind;
  std::string detail;     // "connected to tcp:127.0.0.1:5760", "lost: connection reset by peer", ...
};

/// What counts as connected: TCP once the connection is established, serial once the port is open, UDP and udpin
/// while bytes arrive (a byte within `udp_silence`). Bytes written while a TCP or serial link is down, or before a
/// udpin link has heard anyone, are dropped and counted: stale commands must not reach a flight controller later.
/// A udp link always sends (the far end may answer only once it has heard from us).
class ByteLink {
 public:
  struct Options {
    std::chrono::milliseconds retry{1000};        // between connection attempts
    std::chrono::milliseconds udp_silence{3000};  // udp/udpin: "lost" after this long without a byte
    size_t max_queued_bytes = 1 << 20;            // writes beyond this drop the oldest queued bytes (counted)
    /// udpin: whether a datagram's sender becomes the one we answer (null: any sender, as ArduPilot's udpin).
    /// The companion asks for a valid MAVLink frame, so a stray or hostile datagram cannot take its commands.
    std::function<bool(std::span<const uint8_t>)> adopt_sender = nullptr;
  };
  explicit ByteLink(Endpoint endpoint);
  ByteLink(Endpoint endpoint, Options options);
  ~ByteLink();
  ByteLink(const ByteLink&) = delete;
  ByteLink& operator=(const ByteLink&) = delete;

  /// Does what is ready, never blocking: (re)connects when due, reads, writes queued bytes.
  void poll(std::chrono::steady_clock::time_point now);
  /// Appends the bytes received since the last call to `out`.
  void take_received(std::vector<uint8_t>& out);
  /// Queues `bytes` (never blocks; sent by poll()).
  void write(std::span<const uint8_t> bytes);
  bool connected() const;
  /// Connected / Lost events since the last call, in order.
  std::vector<LinkEvent> take_events();
  uint64_t dropped_bytes() const;
  /// udpin: datagrams dropped because Options::adopt_sender refused their sender.
  uint64_t ignored_datagrams() const;
  const Endpoint& endpoint() const;
  /// The open socket's or serial port's file descriptor (-1 while there is none), so a loop can sleep in poll(2)
  /// until bytes arrive instead of spinning. Only for waiting: reading and writing stay with poll().
  int native_handle() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skyweave::io
