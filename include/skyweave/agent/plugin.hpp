#pragma once
// Mission plug-ins: a shared library, built in its author's own project against an installed skyweave, that
// registers missions into a run's MissionRegistry. `skyweave run|validate|list` loads it when the scenario names it
// (`missions: [build/libmy_missions.so]`) or the command line does (`--missions FILE.so`).
//
// A plug-in defines one registration function and names it once:
//
//   void register_my_missions(skyweave::agent::MissionRegistry& r) {
//     r.add("my-mission", "what it does", [](const skyweave::agent::MissionSetup& s) { ... });
//   }
//   SKYWEAVE_MISSION_PLUGIN(register_my_missions)
//
// The macro defines the versioned C entry points below. C++ types cross the boundary (the registry, the missions),
// so a plug-in only works with the skyweave it was built against: skyweave reads
// skyweave_plugin_built_against_v1() first and refuses a library built against another version.
// Build plug-ins with skyweave_add_mission_library() from the CMake package: a MODULE library whose undefined
// skyweave symbols resolve from the skyweave executable at load time, so one copy of skyweave's code runs.
#include <cstring>
#include <exception>
#include <string>

#include "skyweave/agent/agent.hpp"
#include "skyweave/version.hpp"

namespace skyweave::agent::plugin {

/// Version 1 of the entry points, by their C names (what the loader looks up).
inline constexpr const char* kBuiltAgainstSymbol = "skyweave_plugin_built_against_v1";
inline constexpr const char* kRegisterSymbol = "skyweave_register_missions_v1";
inline constexpr const char* kErrorSymbol = "skyweave_plugin_error_v1";

using BuiltAgainstFn = const char* (*)();
using RegisterFn = int (*)(MissionRegistry*, const char* skyweave_version);
using ErrorFn = const char* (*)();

/// Return values of the register entry point.
enum RegisterStatus : int { kRegistered = 0, kVersionMismatch = 1, kRegistrationFailed = 2 };

/// The body of skyweave_register_missions_v1: checks the host's version, runs the author's function and turns an
/// exception into a status plus a message (exceptions do not cross the C entry point).
template <typename Fn>
int register_checked(MissionRegistry* registry, const char* host_version, Fn&& register_fn, std::string& error) {
  if (host_version == nullptr || std::strcmp(host_version, kVersion) != 0) {
    error = std::string("built against skyweave ") + kVersion + ", loaded by skyweave " +
            (host_version ? host_version : "(unknown)");
    return kVersionMismatch;
  }
  try {
    register_fn(*registry);
    return kRegistered;
  } catch (const std::exception& e) {
    error = e.what();
  } catch (...) {
    error = "registration threw a non-standard exception";
  }
  return kRegistrationFailed;
}

}  // namespace skyweave::agent::plugin

/// Defines the plug-in's entry points around `register_fn`, a `void(skyweave::agent::MissionRegistry&)`.
/// Use it once per library, at namespace scope.
#define SKYWEAVE_MISSION_PLUGIN(register_fn)                                                                    \
  namespace {                                                                                                   \
  std::string skyweave_plugin_last_error_;                                                                     \
  }                                                                                                             \
  extern "C" const char* skyweave_plugin_built_against_v1() { return ::skyweave::kVersion; }                   \
  extern "C" const char* skyweave_plugin_error_v1() { return skyweave_plugin_last_error_.c_str(); }            \
  extern "C" int skyweave_register_missions_v1(::skyweave::agent::MissionRegistry* registry,                   \
                                               const char* skyweave_version) {                                  \
    return ::skyweave::agent::plugin::register_checked(registry, skyweave_version, register_fn,                \
                                                       skyweave_plugin_last_error_);                           \
  }
