#pragma once
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace skyweave::apps {

/// `skyweave agent`: one mission on a companion computer beside a real flight controller (src/companion).
struct AgentArgs {
  std::string mission;
  std::vector<std::string> params;    // --param k=v
  long long id = 0;                   // --id
  long long sysid = 0;                // --sysid (0: the id)
  std::string fc;                     // --fc serial:DEV:BAUD | tcp:HOST:PORT | udp:HOST:PORT | udpin:ADDR:PORT
  std::string net;                    // --net udp:BIND_ADDR:PORT
  std::vector<std::string> peers;     // --peer ID=ADDR:PORT
  std::string log_dir;                // --log
  std::vector<std::string> missions;  // --missions FILE.so
  double telemetry_rate_hz = 10.0;
  bool no_tlog = false;
  std::string signing_key;            // --signing-key HEX (64 hex digits)
};

void add_agent_options(CLI::App& cmd, AgentArgs& args);
/// Exit status: 0 the mission finished and the vehicle is disarmed, 2 bad input, 1 other failure,
/// 128 + N when signal N (SIGINT 130, SIGTERM 143, SIGHUP 129) ended it early (logs complete either way).
int run_agent(const AgentArgs& args);

}  // namespace skyweave::apps
