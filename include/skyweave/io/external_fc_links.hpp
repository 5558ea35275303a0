#pragma once
// The io side of external flight controllers (`fc: {connect: ...}`, engine/external_fc.hpp): one io::ByteLink per
// external vehicle, polled without blocking once per tick from the simulation thread, moving MAVLink bytes both ways
// and reporting connections and losses to the engine (events.csv FC_LINK). Also the two rules a run with an external
// flight controller follows before it starts: every endpoint must parse, and the run is paced to real time.
#include <memory>
#include <optional>

#include "skyweave/engine/scenario.hpp"
#include "skyweave/engine/simulation.hpp"
#include "skyweave/io/byte_link.hpp"

namespace skyweave::io {

/// Parses every external flight controller's endpoint; throws ConfigError "file:line: field 'vehicles.N.fc.connect':
/// ..." for the first bad one.
void check_external_fc_endpoints(const engine::ScenarioConfig& scenario);

/// The run's speed factor (0 = as fast as possible) from --speed (`requested`; nullopt when not given, which means
/// max). An external flight controller lives in real time, so then the run is paced at 1: no --speed means 1, and any
/// other factor (max included) is a ConfigError naming the vehicle.
double run_speed(const engine::ScenarioConfig& scenario, std::optional<double> requested);

class ExternalFcLinks final : public engine::LiveLink {
 public:
  /// One link per external flight controller of `sim` (connections are attempted from the first exchange on).
  explicit ExternalFcLinks(engine::Simulation& sim, ByteLink::Options options = {});
  ~ExternalFcLinks() override;
  void exchange(SimTime now) override;
  /// Connected links (for progress displays and tests).
  size_t connected_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skyweave::io
