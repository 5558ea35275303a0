// A TCP proxy for the companion runtime's link-loss test: listens on 127.0.0.1:LISTEN_PORT and forwards each client
// to TARGET_PORT on 127.0.0.1, bytes unchanged, both ways. The test kills it (SIGKILL: the connection breaks and the
// port stops accepting, as when a flight controller's cable is pulled) and starts it again.
// Usage: skyweave_test_tcp_proxy LISTEN_PORT TARGET_PORT
#include <asio.hpp>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <memory>

namespace {

using asio::ip::tcp;

/// One client and its upstream connection; when either side ends, both close.
struct Session : std::enable_shared_from_this<Session> {
  Session(tcp::socket c, asio::io_context& io) : client(std::move(c)), upstream(io) {}
  tcp::socket client;
  tcp::socket upstream;
  std::array<uint8_t, 4096> up_buf{}, down_buf{};

  void start(const tcp::endpoint& target) {
    auto self = shared_from_this();
    upstream.async_connect(target, [self](const asio::error_code& ec) {
      if (ec) return self->close();
      self->pump(self->client, self->upstream, self->up_buf);
      self->pump(self->upstream, self->client, self->down_buf);
    });
  }
  void pump(tcp::socket& from, tcp::socket& to, std::array<uint8_t, 4096>& buf) {
    auto self = shared_from_this();
    from.async_read_some(asio::buffer(buf), [self, &from, &to, &buf](const asio::error_code& ec, size_t n) {
      if (ec) return self->close();
      asio::async_write(to, asio::buffer(buf.data(), n), [self, &from, &to, &buf](const asio::error_code& wec, size_t) {
        if (wec) return self->close();
        self->pump(from, to, buf);
      });
    });
  }
  void close() {
    asio::error_code ignored;
    client.close(ignored);
    upstream.close(ignored);
  }
};

void accept_loop(tcp::acceptor& acceptor, asio::io_context& io, const tcp::endpoint& target) {
  acceptor.async_accept([&acceptor, &io, target](const asio::error_code& ec, tcp::socket s) {
    if (!ec) std::make_shared<Session>(std::move(s), io)->start(target);
    accept_loop(acceptor, io, target);
  });
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s LISTEN_PORT TARGET_PORT\n", argv[0]);
    return 2;
  }
  const auto loopback = asio::ip::make_address("127.0.0.1");
  asio::io_context io;
  tcp::acceptor acceptor(io);
  const tcp::endpoint listen_at(loopback, static_cast<uint16_t>(std::atoi(argv[1])));
  acceptor.open(listen_at.protocol());
  acceptor.set_option(tcp::acceptor::reuse_address(true));  // restarted at once on the same port
  acceptor.bind(listen_at);
  acceptor.listen();
  accept_loop(acceptor, io, tcp::endpoint(loopback, static_cast<uint16_t>(std::atoi(argv[2]))));
  std::printf("listening\n");
  std::fflush(stdout);
  io.run();
}
