#pragma once
// Reads every datagram waiting on a non-blocking UDP socket, once per tick, for the NCU bridge and the NCU port.
#include <asio.hpp>
#include <cstdint>
#include <span>

namespace skyweave::io {

/// Calls `handle(bytes, sender)` for each datagram waiting now, never blocking. A flood waits for the next ticks
/// (at most kMaxDatagramsPerTick a call) rather than stalling this one; an ICMP error for an earlier send is reported
/// by one read and skipped, and more than kMaxReadErrors of them in a row end the call (never spin on a broken socket).
template <class Buffer, class Handle>
void drain_udp(asio::ip::udp::socket& socket, Buffer& buffer, Handle&& handle) {
  constexpr int kMaxReadErrors = 8;
  constexpr int kMaxDatagramsPerTick = 4096;
  int errors = 0;
  for (int read = 0; read < kMaxDatagramsPerTick; ++read) {
    asio::ip::udp::endpoint from;
    asio::error_code ec;
    const size_t n = socket.receive_from(asio::buffer(buffer), from, 0, ec);
    if (ec == asio::error::would_block || ec == asio::error::try_again) return;
    if (ec && ++errors > kMaxReadErrors) return;
    if (ec) continue;  // e.g. ICMP port unreachable for an earlier send: the peer is not up (yet)
    handle(std::span<const uint8_t>(buffer.data(), n), from);
  }
}

}  // namespace skyweave::io
