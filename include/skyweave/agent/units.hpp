#pragma once
// The agent's units besides the MCU (the paper's NCU, SCU and LU) as small interfaces, so a mission
// runs unchanged in emulation and on a real drone's companion computer (different implementations).
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "skyweave/core/ids.hpp"
#include "skyweave/core/time.hpp"

namespace skyweave::agent {

/// A packet received from the network, with what the radio model knows about it.
struct ReceivedPacket {
  MavId src = 0;
  std::vector<uint8_t> payload;
  SimTime tx_time;
  SimTime rx_time;
  double rss_dbm = 0.0 / 0.0;  // NaN when unknown
  int hops = -1;
};

/// Network control unit: datagrams to other MAVs. Receiving happens through Agent::on_packet.
class Ncu {
 public:
  virtual ~Ncu() = default;
  /// Sends a datagram to one MAV; returns the packet id (unique per run) for correlation in packets.csv.
  virtual uint64_t send(MavId dst, std::span<const uint8_t> payload) = 0;
  /// Sends to every MAV in reach.
  virtual uint64_t broadcast(std::span<const uint8_t> payload) = 0;
  uint64_t send(MavId dst, std::string_view text) {
    return send(dst, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
  }
  uint64_t broadcast(std::string_view text) {
    return broadcast(std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
  }
};

/// Sensor control unit: readings a companion computer gets from its flight controller's sensors, as the flight
/// controller streams them over MAVLink (the SCU reads frames, never the vehicle): SYS_STATUS (voltage, current,
/// remaining), BATTERY_STATUS (consumed charge and energy), SCALED_PRESSURE, VFR_HUD (ground speed, climb).
struct SensorReadings {
  double battery_voltage_v = 0.0;
  double battery_current_a = 0.0;
  int battery_remaining_pct = -1;
  double consumed_mah = 0.0;
  double energy_j = 0.0;         // consumed since boot (BATTERY_STATUS.energy_consumed: 100 J steps)
  double pressure_hpa = 0.0;     // absolute (SCALED_PRESSURE.press_abs)
  double pressure_pa = 0.0;      // the same in pascals
  double temperature_c = 0.0;
  double groundspeed_m_s = 0.0;  // horizontal speed over ground (VFR_HUD.groundspeed)
  double climb_m_s = 0.0;
  SimTime updated;               // sim time of the newest reading
};

class Scu {
 public:
  virtual ~Scu() = default;
  virtual const SensorReadings& readings() const = 0;
};

/// Logging unit: structured lines stamped with sim time; they land in the run's events.csv / agent log.
class Lu {
 public:
  virtual ~Lu() = default;
  virtual void log(std::string_view event, std::string_view detail = {}) = 0;
  /// A named figure of the mission's outcome (a coverage mission's planned energy, cells reached). The emulator
  /// puts each in summary.json under the MAV's `results` (a key given again replaces the value); a runtime
  /// without a summary logs it as an event `result` with detail `key=value`.
  virtual void result(std::string_view key, double value) { log("result", std::string(key) + "=" + std::to_string(value)); }
  virtual void result(std::string_view key, std::string_view text) {
    log("result", std::string(key) + "=" + std::string(text));
  }
};

}  // namespace skyweave::agent
