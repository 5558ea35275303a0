#pragma once
// The agent's client of the MAVLink mission protocol (upload, download, clear, set current) and tracker of
// MISSION_CURRENT / MISSION_ITEM_REACHED. It sits beside the Mcu on the same transport: whoever owns it hands it
// every frame from the flight controller (on_frame) and ticks it (poll); timers run on the agent's clock, from the
// instant a message is sent. Timeouts as QGroundControl's PlanManager (1500 ms,
// 5 retries). The vehicle drives an upload by requesting items (MISSION_REQUEST or _INT, always answered with
// MISSION_ITEM_INT for exactly the seq asked), so a lost request or item is recovered by the vehicle's re-request;
// the client itself only repeats MISSION_COUNT / REQUEST_LIST / REQUEST_INT / CLEAR_ALL / SET_CURRENT.
// One transfer at a time: a second call while busy() gets Busy at once.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "skyweave/agent/clock.hpp"
#include "skyweave/agent/mcu.hpp"
#include "skyweave/core/time.hpp"
#include "skyweave/mavlink/frame.hpp"
#include "skyweave/mission/mission_plan.hpp"

namespace skyweave::mavlink {
class Sender;
}

namespace skyweave::agent {

struct MissionResult {
  enum class Code {
    Success,
    Rejected,       // the vehicle answered MISSION_ACK with an error (see `ack`)
    Timeout,        // no answer after all retries
    Busy,           // another transfer is running
    ProtocolError,  // the vehicle broke the protocol (e.g. requested an item beyond the count)
    Cancelled,      // cancel() was called
  };
  Code code = Code::Success;
  uint8_t ack = 0;     // MAV_MISSION_RESULT when Rejected
  std::string detail;  // human-readable reason, empty on success
  bool ok() const { return code == Code::Success; }
};
/// "success", "rejected: NO_SPACE (vehicle answered ...)", "timeout: ..."
std::string to_string(const MissionResult& r);

class MissionClient {
 public:
  struct Options {
    uint8_t own_sysid = 1;
    uint8_t own_compid = 191;  // MAV_COMP_ID_ONBOARD_COMPUTER
    uint8_t target_sysid = 1;
    uint8_t target_compid = 1;
    Duration timeout = Duration::ms(1500);
    int max_retries = 5;
    /// When set, frames are sent with this sender (e.g. the Mcu's), so the link keeps one sequence counter.
    mavlink::Sender* shared_sender = nullptr;
  };
  using ResultCallback = std::function<void(const MissionResult&)>;
  using DownloadCallback = std::function<void(const MissionResult&, std::vector<mission::MissionItem> items)>;
  using SeqCallback = std::function<void(uint16_t seq)>;

  MissionClient(MavlinkTransport& transport, Options options, Clock clock);
  ~MissionClient();
  MissionClient(const MissionClient&) = delete;
  MissionClient& operator=(const MissionClient&) = delete;

  /// A frame from the flight controller (frames from other systems/components are ignored).
  void on_frame(const mavlink::Frame& frame);
  /// Timeouts and retries. Inline: polled every tick, and with nothing under way it reads only busy_ (the state
  /// behind impl_ is cold; touching it every tick cost cache misses at 1000 MAVs, issue 12).
  void poll() {
    if (busy_) poll_busy();
  }

  /// Uploads plan.items (item 0 = home) as the vehicle's mission.
  void upload(const mission::MissionPlan& plan, ResultCallback done);
  /// Uploads any list (MAV_MISSION_TYPE mission, fence or rally; see mission::fence_items). seq is set to the index.
  void upload_items(std::vector<mission::MissionItem> items, uint8_t mission_type, ResultCallback done);
  /// Downloads the vehicle's list of `mission_type` (for the mission: item 0 = home).
  void download(DownloadCallback done, uint8_t mission_type = mavlink::to_wire(mavlink::MavMissionType::Mission));
  /// MISSION_CLEAR_ALL.
  void clear(ResultCallback done, uint8_t mission_type = mavlink::to_wire(mavlink::MavMissionType::Mission));
  /// MISSION_SET_CURRENT; done once MISSION_CURRENT reports `seq`.
  void set_current(uint16_t seq, ResultCallback done);
  /// Abandons the running transfer (MISSION_ACK OPERATION_CANCELLED to the vehicle); its callback gets Cancelled.
  void cancel();
  bool busy() const;

  /// MISSION_CURRENT's seq changed (also its first report).
  void on_current(SeqCallback cb);
  /// Every MISSION_ITEM_REACHED.
  void on_item_reached(SeqCallback cb);
  std::optional<uint16_t> current_seq() const;
  /// MISSION_CURRENT.total (mission items without home; 0 when the autopilot does not send the extension).
  uint16_t total() const;
  /// MISSION_CURRENT.mission_state (MISSION_STATE; 0 unknown).
  uint8_t mission_state() const;
  std::optional<uint16_t> last_reached() const;

 private:
  struct Impl;
  struct BusyUpdate;
  void poll_busy();
  std::unique_ptr<Impl> impl_;
  bool busy_ = false;  // an operation under way (impl_->op != None); kept by BusyUpdate
};

}  // namespace skyweave::agent
