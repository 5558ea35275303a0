#include "view_command.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <thread>

#include "skyweave/core/settings.hpp"
#include "skyweave/engine/scenario.hpp"
#include "stop_signals.hpp"
#include "view_page.hpp"

namespace skyweave::apps {
namespace {

void require_view_page(const char* what) {
  if (!have_view_page())
    throw ConfigError(std::string(what) +
                      ": this skyweave was built without the web view (SKYWEAVE_WITH_VIEW=OFF: Node.js and npm were "
                      "not found at build time); install them (scripts/install-deps) and rebuild");
}

// "" = 0, the system's choice; otherwise 1..65535
uint16_t parse_port(const std::string& text, const char* option) {
  if (text.empty()) return 0;
  char* end = nullptr;
  const long port = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || port < 0 || port > 65535)
    throw ConfigError(std::string(option) + ": expected a TCP port 1..65535 (or none: a free one), got '" + text + "'");
  return static_cast<uint16_t>(port);
}

void say_where(uint16_t port, const std::string& what) {
  std::cerr << "skyweave: view: http://127.0.0.1:" << port << "/ (" << what << ")" << std::endl;
}

struct ViewArgs {
  std::string run_dir;
  std::string port;
};

// serves until Ctrl-C (or SIGTERM / SIGHUP), then exits 0: ending it is how one stops looking
int serve_replay(const ViewArgs& a) {
  try {
    require_view_page("view");
    io::ViewOptions options;
    options.port = parse_port(a.port, "--port");
    io::RunReplay replay(a.run_dir, std::string(view_page()), options);
    catch_stop_signals();
    std::ostringstream what;
    what << "replay of " << a.run_dir << ", " << replay.vehicles() << " MAVs, " << replay.end_s() << " s; Ctrl-C ends it";
    say_where(replay.port(), what.str());
    while (!stop_signal()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    return 0;
  } catch (const ConfigError& e) {
    std::cerr << "skyweave: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

void add_view_command(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  auto* view = app.add_subcommand("view", "Replay a finished run folder in the web view (a time slider); Ctrl-C ends it");
  view->add_option("run_dir", args->run_dir, "Run folder (telemetry.csv, events.csv, packets.csv, summary.json)")->required();
  view->add_option("--port", args->port, "TCP port on 127.0.0.1 (default: a free one, printed)");
  view->final_callback([args] {
    if (const int rc = serve_replay(*args)) throw CLI::RuntimeError(rc);
  });
}

std::unique_ptr<io::LiveView> open_live_view(const engine::ScenarioConfig& scenario, const std::string& port_text, bool paced) {
  require_view_page("--view");
  io::ViewOptions options;
  options.port = parse_port(port_text, "--view");
  auto view = std::make_unique<io::LiveView>(scenario, std::string(view_page()), options, paced);
  say_where(view->port(), paced ? "live; the page can pause the run" : "live");
  return view;
}

}  // namespace skyweave::apps
