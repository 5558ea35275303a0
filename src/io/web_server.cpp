// Compiled as C++17 (see web_server.hpp). asio::asio defines ASIO_STANDALONE: websocketpp runs on the asio skyweave
// already uses, not Boost's.
#include "web_server.hpp"

#include <atomic>
#include <chrono>
#include <map>
#include <stdexcept>
#include <pthread.h>
#include <sys/resource.h>
#include <thread>
#include <unistd.h>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

namespace skyweave::io {

using Server = websocketpp::server<websocketpp::config::asio>;

struct WebServer::Impl {
  Options options;
  Handlers handlers;
  Server server;
  std::thread thread;
  std::map<ConnectionId, websocketpp::connection_hdl> open;  // server's thread only
  ConnectionId next_id = 1;
  uint64_t dropped = 0;

  void serve_http(websocketpp::connection_hdl hdl) {
    Server::connection_ptr con = server.get_con_from_hdl(hdl);
    const std::string& resource = con->get_resource();
    if (resource == "/" || resource.rfind("/?", 0) == 0) {
      con->set_status(websocketpp::http::status_code::ok);
      con->append_header("Content-Type", "text/html; charset=utf-8");
      con->append_header("Cache-Control", "no-store");
      con->set_body(options.page);
    } else {
      con->set_status(websocketpp::http::status_code::not_found);
      con->append_header("Content-Type", "text/plain");
      con->set_body("not found: skyweave serves its view at / and the WebSocket at /ws\n");
    }
  }

  ConnectionId id_of(websocketpp::connection_hdl hdl) const {
    const auto locked = hdl.lock();
    for (const auto& [id, h] : open)
      if (h.lock() == locked) return id;
    return 0;
  }
};

WebServer::WebServer(Options options, Handlers handlers) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.options = std::move(options);
  s.handlers = std::move(handlers);
  s.server.clear_access_channels(websocketpp::log::alevel::all);  // quiet: skyweave says what matters on stderr
  s.server.clear_error_channels(websocketpp::log::elevel::all);
  s.server.init_asio();
  s.server.set_reuse_addr(true);
  s.server.set_http_handler([&s](websocketpp::connection_hdl h) { s.serve_http(h); });
  s.server.set_validate_handler([&s](websocketpp::connection_hdl h) {
    return s.server.get_con_from_hdl(h)->get_resource() == "/ws";
  });
  s.server.set_open_handler([&s](websocketpp::connection_hdl h) {
    const ConnectionId id = s.next_id++;
    s.open[id] = h;
    if (s.handlers.opened) s.handlers.opened(id);
  });
  s.server.set_close_handler([&s](websocketpp::connection_hdl h) { s.open.erase(s.id_of(h)); });
  s.server.set_fail_handler([&s](websocketpp::connection_hdl h) { s.open.erase(s.id_of(h)); });
  s.server.set_message_handler([&s](websocketpp::connection_hdl h, Server::message_ptr msg) {
    if (s.handlers.message) s.handlers.message(s.id_of(h), msg->get_payload());
  });
  std::error_code ec;
  const asio::ip::address address = asio::ip::make_address(s.options.address, ec);
  if (ec) throw std::runtime_error("view: bad address '" + s.options.address + "': " + ec.message());
  s.server.listen(asio::ip::tcp::endpoint(address, s.options.port), ec);
  if (ec)
    throw std::runtime_error("view: cannot listen on " + s.options.address + ":" + std::to_string(s.options.port) +
                             ": " + ec.message());
  s.server.start_accept(ec);
  if (ec) throw std::runtime_error("view: cannot accept connections: " + ec.message());
}

WebServer::~WebServer() {
  Impl& s = *impl_;
  if (!s.thread.joinable()) return;
  std::atomic<bool> closed{false};
  s.server.get_io_service().post([&s, &closed] {
    std::error_code ec;
    s.server.stop_listening(ec);
    for (const auto& [id, h] : s.open) s.server.close(h, websocketpp::close::status::going_away, "run over", ec);
    closed = s.open.empty();
  });
  // the frames still queued (the run's last one, "end") and the close handshakes get up to a second to go out
  for (int i = 0; i < 100 && !closed; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    s.server.get_io_service().post([&s, &closed] { closed = s.open.empty(); });
  }
  s.server.get_io_service().post([&s] { s.server.stop(); });
  s.thread.join();
}

uint16_t WebServer::port() const {
  std::error_code ec;
  const auto endpoint = impl_->server.get_local_endpoint(ec);
  return ec ? 0 : endpoint.port();
}

namespace {
// The simulation's thread should win the CPU from this one when they share a core. nice +10 (a tenth of a nice-0
// thread's CFS weight, sched(7)) rather than SCHED_IDLE or +19: on a machine busy with other work an idle-class
// thread gets almost no time and the page would stop moving, while the view needs well under 1 % of a core.
// On Linux the nice value is a thread's own (setpriority(2), "a per-thread attribute"); a failure leaves it at 0.
void lower_this_threads_priority() {
  (void)setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 10);
  (void)pthread_setname_np(pthread_self(), "sw-view");  // so top -H and /proc/PID/task/*/comm tell it apart
}
websocketpp::frame::opcode::value opcode(bool binary) {
  return binary ? websocketpp::frame::opcode::binary : websocketpp::frame::opcode::text;
}
}  // namespace

void WebServer::start() {
  Impl& s = *impl_;
  s.thread = std::thread([&s] {
    lower_this_threads_priority();
    s.server.run();
  });
}

void WebServer::post(std::function<void()> task) { impl_->server.get_io_service().post(std::move(task)); }

void WebServer::after(long delay_ms, std::function<void()> task) {
  impl_->server.set_timer(delay_ms, [task = std::move(task)](const std::error_code& ec) {
    if (!ec) task();  // cancelled when the server stops
  });
}

void WebServer::send(ConnectionId id, const std::string& data, bool binary) {
  const auto it = impl_->open.find(id);
  if (it == impl_->open.end()) return;
  std::error_code ec;
  impl_->server.send(it->second, data, opcode(binary), ec);  // a closing connection: nothing to do
}

size_t WebServer::idle_connections() const {
  Impl& s = *impl_;
  size_t idle = 0;
  for (const auto& [id, h] : s.open) {
    std::error_code ec;
    Server::connection_ptr con = s.server.get_con_from_hdl(h, ec);
    if (!ec && con->get_buffered_amount() == 0) ++idle;
  }
  return idle;
}

size_t WebServer::send_all(const std::string& data, bool binary) {
  Impl& s = *impl_;
  size_t sent = 0;
  for (const auto& [id, h] : s.open) {
    std::error_code ec;
    Server::connection_ptr con = s.server.get_con_from_hdl(h, ec);
    if (ec) continue;
    if (con->get_buffered_amount() > s.options.max_queued_bytes) {
      ++s.dropped;
      continue;
    }
    con->send(data, opcode(binary));
    ++sent;
  }
  return sent;
}

size_t WebServer::connections() const { return impl_->open.size(); }

uint64_t WebServer::frames_dropped() const { return impl_->dropped; }

}  // namespace skyweave::io
