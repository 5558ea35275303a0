#pragma once
// summary.json of a companion-computer run: the keys a `skyweave run` writes (so `skyweave analyze` and scripts read
// both), plus what only a real run has: the signal that ended it, the flight-controller link and the NCU counters.
#include <string>

#include "fc_signing.hpp"
#include "recorder.hpp"
#include "skyweave/agent/mcu.hpp"
#include "skyweave/companion/agent_runtime.hpp"
#include "skyweave/companion/udp_ncu.hpp"
#include "skyweave/io/byte_link.hpp"
#include "skyweave/io/signal_name.hpp"

namespace skyweave::companion {

struct SummaryInputs {
  const RuntimeOptions& options;
  SimTime end;
  const RunResult& result;
  engine::Recorder& recorder;
  double flight_time_s;
  uint64_t packets_sent;
  uint64_t packets_before_start;
  const UdpNcu& ncu;
  const io::ByteLink& fc;
  uint64_t link_connections;
  uint64_t link_losses;
  const agent::Mcu& mcu;
  const FcSigningStats* signing;  // null without --signing-key
};

using io::signal_name;  // "SIGINT", "SIGTERM", "SIGHUP", else "signal N"

/// Writes options.log_dir/summary.json.
void write_summary(const SummaryInputs& in);

}  // namespace skyweave::companion
