#pragma once
// A small HTTP + WebSocket server on its own thread (websocketpp over standalone asio, Debian libwebsocketpp-dev):
// GET / answers with one page, /ws upgrades to a WebSocket. The live view (live_view.cpp) pushes frames through it;
// a browser that reads too slowly loses frames instead of holding anything up. Its thread (named "sw-view") runs at
// a lower priority than the simulation's (nice +10), so on a small machine it yields to the engine.
// This header and web_server.cpp are C++17: websocketpp 0.8 does not compile as C++20 (CMakeLists.txt says how).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace skyweave::io {

class WebServer {
 public:
  using ConnectionId = uint64_t;
  struct Options {
    std::string address = "127.0.0.1";
    uint16_t port = 0;  // 0: the system picks one (port() says which)
    std::string page;   // served at GET / as text/html
    /// A connection with more than this many bytes still queued gets no new frames until it drains.
    size_t max_queued_bytes = 4u << 20;
  };
  /// Called on the server's thread. Set them before start().
  struct Handlers {
    std::function<void(ConnectionId)> opened;
    std::function<void(ConnectionId, const std::string&)> message;
  };

  /// Binds and listens; throws std::runtime_error naming the address when that fails (port in use, bad address).
  WebServer(Options options, Handlers handlers);
  ~WebServer();  // stops the thread and closes every connection
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  uint16_t port() const;
  /// Starts the server's thread.
  void start();
  /// Runs `task` on the server's thread (from any thread).
  void post(std::function<void()> task);
  /// Runs `task` on the server's thread after `delay_ms` (from the server's thread).
  void after(long delay_ms, std::function<void()> task);
  /// On the server's thread only: one frame (text, or binary when `binary`) to one connection, or to every open
  /// connection that is keeping up (send_all returns how many got it).
  void send(ConnectionId id, const std::string& data, bool binary = false);
  size_t send_all(const std::string& data, bool binary = false);
  /// Open WebSocket connections (server's thread).
  size_t connections() const;
  /// Open connections whose queue of unsent frames is empty: they would take a new frame at once (server's thread).
  size_t idle_connections() const;
  /// Frames left out because a connection was too far behind (server's thread).
  uint64_t frames_dropped() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skyweave::io
