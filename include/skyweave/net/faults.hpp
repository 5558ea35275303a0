#pragma once
// Scheduled network faults (`network: faults:`, docs/scenario-format.md#network-faults): time windows of total
// packet loss or of a partition, applied by a decorator over any network model. Decided by each packet's send time
// and its end points only, so faults are deterministic and need no randomness or wall clock.
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "skyweave/core/settings.hpp"
#include "skyweave/net/network_model.hpp"

namespace skyweave::net {

/// One `faults:` entry: during [from, to) of simulated time every packet is lost (total_loss), or packets between
/// MAVs of different groups are (partition; MAVs in no group form one more group together).
struct FaultWindow {
  enum class Kind { TotalLoss, Partition };
  SimTime from;
  SimTime to;
  Kind kind = Kind::TotalLoss;
  std::vector<std::vector<MavId>> groups;  // partition only
  /// True when this window cuts the link src -> dst for a packet sent at `t`.
  bool cuts(MavId src, MavId dst, SimTime t) const;
};

struct FaultSchedule {
  std::vector<FaultWindow> windows;  // in scenario order
  bool empty() const { return windows.empty(); }
  /// The reason of the first window that cuts src -> dst at `t` (total_loss or partition), None when none does.
  LossReason cut(MavId src, MavId dst, SimTime t) const;
};

/// The settings key the faults live under inside `network:`.
inline constexpr const char* kFaultsKey = "faults";

/// Reads `faults.N.{from_s,to_s,loss,partition}` from the network settings. Throws ConfigError with the file:line
/// of the offending field: unknown keys, a window that is empty or negative, both or neither of loss/partition,
/// a MAV in two groups, or (when `vehicle_ids` is given) a MAV that is not in the scenario.
FaultSchedule fault_schedule_from_settings(const Settings& network, const std::set<MavId>* vehicle_ids = nullptr);

/// `model` with `schedule` applied: packets every intended receiver of which is cut are never handed to the model
/// (lost at once, as if the radio were off); deliveries across a cut of the others are discarded and their records
/// say why. Returns `model` itself when the schedule is empty. Keeps the model's name and counters.
std::unique_ptr<NetworkModel> with_faults(std::unique_ptr<NetworkModel> model, FaultSchedule schedule);

}  // namespace skyweave::net
