#pragma once
// The messages the view's page reads (web/view/PROTOCOL.md says them field by field), shared by the live view and
// the replay of a finished run, so both draw the same picture from the same facts: JSON for the rare ones (hello,
// end), a binary frame of typed columns for the 15-a-second one, which the page reads without parsing.
#include <deque>
#include <set>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "skyweave/engine/run_observer.hpp"
#include "skyweave/io/live_view.hpp"
#include "web_server.hpp"

namespace skyweave::io {

/// What colour a MAV gets. Failed wins: a failsafe or a failed mission (docs/missions.md's outcome convention).
enum class ViewState : uint8_t { Ground = 0, Armed = 1, Flying = 2, Landing = 3, Failed = 4 };
inline constexpr const char* kViewStateNames[] = {"ground", "armed", "flying", "landing", "failed"};

/// Landing: airborne in LAND or RTL, the modes in which ArduCopter descends to land on its own.
ViewState view_state(const engine::MavSample& mav, bool failed);

/// The MAVs marked failed by the events seen so far (FAILSAFE, mission_error, MISSION_END "failed...").
class FailureMarks {
 public:
  void note(const engine::EventSample& e);
  bool failed(MavId id) const { return failed_.count(id) != 0; }

 private:
  std::set<MavId> failed_;
};

/// The last `capacity` events, for a page that connects mid-run (its log panel starts with them).
class RecentEvents {
 public:
  explicit RecentEvents(size_t capacity) : capacity_(capacity) {}
  void add(const engine::EventSample& e);
  nlohmann::json to_json() const;

 private:
  size_t capacity_;
  std::deque<engine::EventSample> events_;
};

struct FrameInfo {
  double speed_x = 0;  // simulated seconds per wall second since the previous frame (0: unknown, e.g. replay)
  bool paused = false;
  bool over = false;   // the run has ended
};

/// The binary frame's first four bytes, "SWF1" read as a little-endian uint32 (PROTOCOL.md).
inline constexpr uint32_t kViewFrameMagic = 0x31465753;
/// One frame message, binary: every MAV (columns), the events and packets since the previous frame. Written into
/// `out` (its capacity kept from frame to frame).
void frame_binary(const engine::RunSnapshot& s, const FailureMarks& failures, const FrameInfo& info, std::string& out);
nlohmann::json event_json(const engine::EventSample& e);

/// The view's server, listening but not started (start() it once the owner holds it: handlers may run at once);
/// ConfigError naming `option` (and the address) when it cannot listen.
std::unique_ptr<WebServer> listen_for_view(const ViewOptions& options, std::string page, WebServer::Handlers handlers,
                                             const char* option);

}  // namespace skyweave::io
