#pragma once
// The real-drone runtime: one mission on a companion computer beside a real flight controller. It gives the mission
// the same AgentContext as the emulator (include/skyweave/agent/agent.hpp: MCU, NCU, SCU, LU, timers), but time is
// the steady clock (nanoseconds since the runtime started), the MCU's bytes go over a ByteLink (serial, TCP or UDP)
// and the NCU's packets over UDP in the NCU wire format (docs/ncu-protocol.md). It writes the run folder a
// `skyweave run` writes (events.csv, telemetry.csv, packets.csv, mav-<id>.tlog, summary.json), so the same tools
// compare a real flight with an emulated one.
//
// One thread, one loop: it sleeps in poll(2) until the next timer, agent tick, telemetry row or hello is due or
// bytes arrive (at most 100 ms, the MCU's heartbeat and retry clock), then does what is due.
#include <atomic>
#include <memory>
#include <optional>
#include <string>

#include "skyweave/agent/agent.hpp"
#include "skyweave/companion/udp_ncu.hpp"
#include "skyweave/core/time.hpp"
#include "skyweave/io/byte_link.hpp"
#include "skyweave/mavlink/signing.hpp"

namespace skyweave::companion {

struct RuntimeOptions {
  MavId id = 0;                  // this MAV's id on the network
  uint8_t sysid = 1;             // the flight controller's MAVLink system id (ArduPilot SYSID_THISMAV)
  std::string mission;           // its registered name, for the logs
  io::Endpoint fc;               // --fc
  io::ByteLink::Options fc_link;
  UdpNcu::Options net;           // --net, --peer
  std::string log_dir;           // created if missing
  double telemetry_rate_hz = 10.0;
  Duration hello_period = Duration::s(1);
  bool write_tlog = true;
  std::optional<mavlink::SigningKey> signing_key;  // --signing-key: sign to, and require signing from, the FC
};

struct RunResult {
  bool mission_finished = false;
  std::string outcome;
  int signal = 0;  // the signal that ended the run early; 0 when the mission ended it
};

class AgentRuntime {
 public:
  /// Creates the log folder and its files and binds the NCU's sockets (ConfigError naming --log or --net).
  /// Connecting to the flight controller starts in run() and never fails: it waits and retries.
  AgentRuntime(RuntimeOptions options, std::unique_ptr<agent::Agent> mission);
  ~AgentRuntime();
  AgentRuntime(const AgentRuntime&) = delete;
  AgentRuntime& operator=(const AgentRuntime&) = delete;

  /// Flies the mission: it starts once the flight controller's heartbeat and a position have been seen, and the run
  /// ends when it has finished and the vehicle is disarmed, or as soon as `stop` holds a signal number (Ctrl-C,
  /// SIGTERM, SIGHUP). Either way every log is flushed and summary.json written before it returns.
  RunResult run(const std::atomic<int>& stop);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skyweave::companion
