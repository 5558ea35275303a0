#pragma once
// Ground-station links: the live edge between real MAVLink tools (QGroundControl, MAVProxy, MAVSDK,
// pymavlink) and the emulated flight controllers. Each MAV listens on TCP base_port + 10*(id-1) like
// ArduPilot SITL, and shows its flight controller's 8-bit system id there (mavlink_sysid_of: MAV 256 is system 1,
// alone on its port); optionally MAVs 1..255 share one UDP link to a ground station (QGroundControl listens on
// 14550), where every system id must be one vehicle's. Sockets are polled without blocking once per tick from the simulation thread, so they never
// change what the simulation computes except through the MAVLink bytes they carry.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "skyweave/engine/simulation.hpp"

namespace skyweave::io {

/// Which kinds of ground-station link require MAVLink 2 signed frames when the scenario has a signing key
/// (ArduPilot applies its key to every channel; a link left open here is one whose traffic is trusted, e.g. a
/// wired or loopback-only ground station). The agents' own links never use signing.
struct SigningLinks {
  bool tcp = true;
  bool udp = true;
};

/// Parses --signing-links: "tcp,udp" (the default), "tcp", "udp" or "none". Throws ConfigError on other text.
SigningLinks parse_signing_links(const std::string& text);

struct GcsOptions {
  std::string bind_address = "127.0.0.1";
  SigningLinks signing;                // applies only with a signing key
  int tcp_base_port = 5760;            // MAV id i listens on tcp_base_port + 10 * (i - 1); 0 = no TCP
  std::optional<std::string> udp_target;  // "127.0.0.1:14550": one shared UDP link to a ground station
};

/// Everything GcsLinks would refuse for these vehicles, before a run folder exists: the bind address, each MAV's TCP
/// port (in range, free to bind now: it is bound and closed again) and the UDP target. Throws ConfigError.
void check_gcs_options(const GcsOptions& options, const std::vector<MavId>& ids);

/// Parses "udp:HOST:PORT" (as given to --gcs). Throws ConfigError on bad text.
std::string parse_gcs_udp_spec(const std::string& spec);

class GcsLinks final : public engine::LiveLink {
 public:
  /// Opens the sockets; throws ConfigError naming the port when one cannot be bound.
  GcsLinks(engine::Simulation& sim, const GcsOptions& options);
  ~GcsLinks() override;
  void exchange(SimTime now) override;
  /// Connected TCP clients, all MAVs together (for progress displays and tests).
  size_t client_count() const;
  int tcp_port_of(MavId id) const;
  /// MAVs above 255 left off the shared UDP link (their system ids repeat lower MAVs'); empty without one.
  const std::vector<MavId>& not_on_udp() const;
  /// Frames dropped for TCP clients that did not read fast enough (oldest first; see gcs_links.cpp).
  uint64_t dropped_frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skyweave::io
