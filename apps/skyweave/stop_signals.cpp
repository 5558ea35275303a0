#include "stop_signals.hpp"

#include <atomic>
#include <csignal>
#include <cstring>

namespace skyweave::apps {
namespace {
std::atomic<int> g_signal{0};
void on_signal(int s) { g_signal = s; }
}  // namespace

void catch_stop_signals() {
  struct sigaction sa{};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);  // no SA_RESTART: a sleeping poll(2) or pacer wait ends at once
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaction(s, &sa, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
}

const std::atomic<int>& stop_signal() { return g_signal; }

}  // namespace skyweave::apps
