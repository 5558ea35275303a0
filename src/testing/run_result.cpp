// RunResult: questions about one finished run, answered from its events and packets.
#include "skyweave/testing/mission_test.hpp"

namespace skyweave::testing {

namespace {
constexpr const char* kMissionEnd = "MISSION_END";  // the engine's event when a mission finishes; detail = outcome
}

std::string RunResult::outcome(MavId mav) const {
  for (const auto& e : data_.events)
    if (e.mav == mav && e.event == kMissionEnd) return e.detail;
  return "";
}

bool RunResult::finished(MavId mav) const { return first_event_s(mav, kMissionEnd).has_value(); }

std::vector<analysis::EventRow> RunResult::events(MavId mav) const {
  std::vector<analysis::EventRow> out;
  for (const auto& e : data_.events)
    if (e.mav == mav) out.push_back(e);
  return out;
}

bool RunResult::has_event(MavId mav, const std::string& event) const { return first_event_s(mav, event).has_value(); }

std::optional<double> RunResult::first_event_s(MavId mav, const std::string& event) const {
  for (const auto& e : data_.events)
    if (e.mav == mav && e.event == event) return e.time_s;
  return std::nullopt;
}

std::vector<analysis::PacketRow> RunResult::packets_from(MavId src) const {
  std::vector<analysis::PacketRow> out;
  for (const auto& p : data_.packets)
    if (p.src == src) out.push_back(p);
  return out;
}

}  // namespace skyweave::testing
