#pragma once
// Loads mission plug-ins (include/skyweave/agent/plugin.hpp) with dlopen and registers their missions.
#include <memory>
#include <string>
#include <vector>

#include "skyweave/agent/agent.hpp"

namespace skyweave::apps {

/// One library to load: the path to open and where it was named, for errors ("scenario.yaml:4: field
/// 'missions.0'" or "--missions").
struct MissionLibrarySpec {
  std::string path;
  std::string where;
};

/// The loaded libraries. Their code stays mapped until the process exits (no dlclose): agents, timers and
/// strings made by it may be referenced until the very end of a run. Keep this object alive as long as the
/// registry the missions went into.
class MissionPlugins {
 public:
  MissionPlugins();
  ~MissionPlugins();
  MissionPlugins(MissionPlugins&&) noexcept;
  MissionPlugins& operator=(MissionPlugins&&) noexcept;

  /// Opens `spec.path`, checks it is a skyweave mission plug-in built against this skyweave version and adds its
  /// missions to `registry`. Throws ConfigError naming `spec.where` and the file otherwise, and when a mission
  /// name is already registered.
  void load(const MissionLibrarySpec& spec, agent::MissionRegistry& registry);

 private:
  // each library registers into its own registry first, so name clashes are caught instead of overwritten
  std::vector<std::unique_ptr<agent::MissionRegistry>> own_registries_;
};

}  // namespace skyweave::apps
