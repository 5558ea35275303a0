#include "standard_modes.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "modes/mode.hpp"
#include "modes/mode_table.hpp"
#include "vehicle.hpp"

namespace skyweave::autopilot {
namespace {

// MAV_STANDARD_MODE of a mode number, from the mode table (0 = NON_STANDARD for numbers without a mode)
uint8_t standard_mode(ModeNumber m) {
  const ModeInfo* info = find_mode_info(static_cast<uint32_t>(m));
  return info != nullptr ? static_cast<uint8_t>(info->standard_mode) : 0;
}

mavlink::AvailableModes available_mode(const Vehicle& v, size_t i) {
  const Mode& mode = *v.modes()[i];
  mavlink::AvailableModes m;
  m.number_modes = static_cast<uint8_t>(v.modes().size());
  m.mode_index = static_cast<uint8_t>(i + 1);
  m.standard_mode = standard_mode(mode.number());
  m.custom_mode = static_cast<uint32_t>(mode.number());
  m.properties = 0;  // every mode is user-selectable and none is "advanced"
  std::strncpy(m.mode_name.data(), mode.name(), m.mode_name.size() - 1);
  return m;
}

}  // namespace

bool send_available_modes(const Vehicle& v, uint32_t index, mavlink::Sender& sender, mavlink::FrameBuffer& out) {
  const size_t n = v.modes().size();
  if (index > n) return false;
  if (index == 0) {
    for (size_t i = 0; i < n; ++i) sender.send(available_mode(v, i), out);
  } else {
    sender.send(available_mode(v, index - 1), out);
  }
  return true;
}

mavlink::CurrentMode make_current_mode(const Vehicle& v) {
  mavlink::CurrentMode m;
  m.custom_mode = v.mode_number();
  m.intended_custom_mode = v.mode_number();
  m.standard_mode = standard_mode(static_cast<ModeNumber>(v.mode_number()));
  return m;
}

StandardModes::StandardModes(const Vehicle& vehicle, TelemetryService& telemetry) : vehicle_(vehicle) {
  telemetry.add_responder(mavlink::AvailableModes::kId,
                          [this](Channel& ch, const CommandRequest& cmd) { return request_available_modes(ch, cmd); });
}

MavResult StandardModes::request_available_modes(Channel& ch, const CommandRequest& cmd) const {
  const float index = cmd.param2;
  if (!(index >= 0.0f) || index != std::floor(index)) return MavResult::Failed;
  const bool sent = send_available_modes(vehicle_, static_cast<uint32_t>(index), ch.sender, ch.outbox_to_fill());
  return sent ? MavResult::Accepted : MavResult::Failed;
}

}  // namespace skyweave::autopilot
