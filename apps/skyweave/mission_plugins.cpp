#include "mission_plugins.hpp"

#include <dlfcn.h>

#include <filesystem>

#include "skyweave/agent/plugin.hpp"
#include "skyweave/version.hpp"

namespace skyweave::apps {
namespace {

[[noreturn]] void fail(const MissionLibrarySpec& spec, const std::string& problem) {
  throw ConfigError(spec.where + ": mission library " + spec.path + ": " + problem);
}

// dlopen searches LD_LIBRARY_PATH and the system folders for a bare file name; a scenario or command line
// naming "libx.so" means the file in the current folder.
std::string openable_path(const std::string& path) {
  return path.find('/') == std::string::npos ? "./" + path : path;
}

void* open_library(const MissionLibrarySpec& spec) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(spec.path, ec)) fail(spec, "no such file");
  // RTLD_NOW: a missing symbol (a library built against another skyweave) fails here, not mid-run.
  // RTLD_LOCAL: two plug-ins' own symbols never interpose each other.
  void* handle = dlopen(openable_path(spec.path).c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    const std::string text = why ? why : "unknown dlopen error";
    const bool undefined = text.find("undefined symbol") != std::string::npos;
    fail(spec, "cannot be loaded: " + text +
                   (undefined ? " (was it built against another skyweave version, or linked without "
                                "skyweave_add_mission_library?)"
                              : ""));
  }
  return handle;
}

template <typename Fn>
Fn find_symbol(void* handle, const char* name) {
  dlerror();  // clear
  return reinterpret_cast<Fn>(dlsym(handle, name));
}

void check_built_against(void* handle, const MissionLibrarySpec& spec) {
  const auto built_against = find_symbol<agent::plugin::BuiltAgainstFn>(handle, agent::plugin::kBuiltAgainstSymbol);
  if (built_against == nullptr || find_symbol<agent::plugin::RegisterFn>(handle, agent::plugin::kRegisterSymbol) == nullptr)
    fail(spec, std::string("not a skyweave mission plug-in (no ") + agent::plugin::kRegisterSymbol +
                   " entry point; define one with SKYWEAVE_MISSION_PLUGIN from skyweave/agent/plugin.hpp)");
  const std::string version = built_against();
  if (version != kVersion)
    fail(spec, "built against skyweave " + version + ", but this is skyweave " + kVersion +
                   "; rebuild it against this version");
}

void register_from(void* handle, const MissionLibrarySpec& spec, agent::MissionRegistry& into) {
  const auto register_fn = find_symbol<agent::plugin::RegisterFn>(handle, agent::plugin::kRegisterSymbol);
  const int status = register_fn(&into, kVersion);
  if (status == agent::plugin::kRegistered) return;
  const auto error_fn = find_symbol<agent::plugin::ErrorFn>(handle, agent::plugin::kErrorSymbol);
  const std::string why = error_fn ? error_fn() : "";
  fail(spec, "registering its missions failed (status " + std::to_string(status) + ")" + (why.empty() ? "" : ": " + why));
}

void add_all(const agent::MissionRegistry& own, const MissionLibrarySpec& spec, agent::MissionRegistry& registry) {
  const auto missions = own.list();
  if (missions.empty()) fail(spec, "registers no missions");
  for (const auto& [name, description] : missions) {
    if (registry.has(name))
      fail(spec, "registers mission '" + name + "', which is already registered (built in or by another library)");
    auto factory = [&own, mission = name](const agent::MissionSetup& setup) { return own.create(mission, setup); };
    if (const agent::ParamSpecs* params = own.params(name)) {
      registry.add(name, description, *params, std::move(factory));  // declared: `skyweave list` shows them
    } else {
      registry.add(name, description, std::move(factory));
    }
  }
}

}  // namespace

MissionPlugins::MissionPlugins() = default;
MissionPlugins::~MissionPlugins() = default;
MissionPlugins::MissionPlugins(MissionPlugins&&) noexcept = default;
MissionPlugins& MissionPlugins::operator=(MissionPlugins&&) noexcept = default;

void MissionPlugins::load(const MissionLibrarySpec& spec, agent::MissionRegistry& registry) {
  void* handle = open_library(spec);
  check_built_against(handle, spec);
  auto own = std::make_unique<agent::MissionRegistry>();
  register_from(handle, spec, *own);
  own_registries_.push_back(std::move(own));  // before add_all: the registry's factories point into it
  add_all(*own_registries_.back(), spec, registry);
}

}  // namespace skyweave::apps
