#pragma once
// Checking an ArduPilot parameter before a run: the scenario loader calls this for `autopilot:` maps and .parm files
// so an unknown or read-only name is reported with its file and line, before any run folder exists.
#include <optional>
#include <string>
#include <string_view>

namespace skyweave::autopilot {

/// Why `name = value` cannot be set at boot on the built-in flight controller, or nullopt when it can: "unknown
/// ArduCopter parameter 'X' (did you mean Y?)", "parameter 'X' is read-only", "parameter 'X': value is not finite".
std::optional<std::string> param_override_problem(std::string_view name, double value);

}  // namespace skyweave::autopilot
