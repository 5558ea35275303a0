#pragma once
// COMMAND_LONG / COMMAND_INT: decodes both into one CommandRequest, runs the handler registered for its MAV_CMD
// and answers with exactly one COMMAND_ACK (MAV_RESULT_UNSUPPORTED for commands nobody registered), as
// ArduPilot's GCS_MAVLINK::handle_command_int_packet does. COMMAND_LONG's param5/6 land in x/y unscaled.
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>

#include "channel.hpp"
#include "message_router.hpp"

namespace skyweave::autopilot {

/// MAV_RESULT
enum class MavResult : uint8_t { Accepted = 0, TemporarilyRejected = 1, Denied = 2, Unsupported = 3, Failed = 4 };

/// COMMAND_LONG and COMMAND_INT in one shape.
struct CommandRequest {
  uint16_t command = 0;
  float param1 = 0, param2 = 0, param3 = 0, param4 = 0;
  double x = 0, y = 0;  // COMMAND_INT: degrees (from degE7); COMMAND_LONG: param5/param6
  float z = 0;          // COMMAND_INT z / COMMAND_LONG param7
  uint8_t frame = 0;
  bool is_int = false;
};

/// A float command parameter as the integer it stands for (a mode, a message id, a sequence number): its whole part,
/// as ArduPilot's C casts take it, or nullopt when it is not finite or outside the type's range. Casting such a value
/// is undefined behaviour in C++ (fuzz/copter_fuzz.cpp found DO_SET_MODE with param1 = -12106.9).
template <class Int>
std::optional<Int> param_as(double value) {
  if (!std::isfinite(value)) return std::nullopt;
  const double whole = std::trunc(value);
  if (whole < static_cast<double>(std::numeric_limits<Int>::min()) ||
      whole > static_cast<double>(std::numeric_limits<Int>::max()))
    return std::nullopt;
  return static_cast<Int>(whole);
}

/// Where a command came from (its COMMAND_ACK goes back there).
struct CommandSource {
  Channel& channel;
  uint8_t sysid;
  uint8_t compid;
};

class CommandService {
 public:
  using Handler = std::function<MavResult(const CommandSource&, const CommandRequest&)>;

  /// Registers COMMAND_LONG and COMMAND_INT with the router.
  explicit CommandService(MessageRouter& router);
  /// The handler of one MAV_CMD; a second handler for the same command is a programming error.
  void add(uint16_t command, Handler handler);
  /// Runs the command and sends its COMMAND_ACK on src.channel.
  void handle(const CommandSource& src, const CommandRequest& cmd) const;

 private:
  MavResult run(const CommandSource& src, const CommandRequest& cmd) const;
  std::map<uint16_t, Handler> handlers_;
};

}  // namespace skyweave::autopilot
