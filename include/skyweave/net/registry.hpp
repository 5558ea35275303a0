#pragma once
// Explicit registry of network models by name ("range", "wifi", ...). The app calls
// register_builtin_network_models() (and e.g. the ns-3 backend's own registration) once; no static initialisers.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "skyweave/core/rng.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/net/network_model.hpp"

namespace skyweave::net {

/// What a model factory gets: the `network:` settings (YAML keys flattened with dots), the scenario's RNG
/// streams and the facts the engine owns. Borrowed for the duration of the factory call only; models copy what
/// they keep.
struct ModelContext {
  const Settings& settings;
  const RngStreams& streams;
  /// The run folder, where models that write traces put them (ns-3 pcap files); models that write no files
  /// ignore it. Empty when no run folder exists (tests): such a model must then refuse to write.
  std::string run_dir = {};
};

class NetworkRegistry {
 public:
  using Factory = std::function<std::unique_ptr<NetworkModel>(const ModelContext&)>;
  /// Wraps a built model when the settings have the decorator's key (e.g. `faults`); gets the whole `network:`
  /// settings and reads only its own key's subtree. Throws ConfigError for bad settings under that key.
  using Decorator = std::function<std::unique_ptr<NetworkModel>(std::unique_ptr<NetworkModel>, const Settings&)>;

  /// Registers a factory; registering a name twice is a programming error (asserts).
  void add(std::string name, Factory factory);
  /// Registers a decorator for the settings under `key`, which every model's factory then never sees; applied in
  /// registration order. Registering a key twice is a programming error (asserts).
  void add_decorator(std::string key, Decorator decorator);
  /// Builds the named model, then applies the decorators whose keys the settings have. Unknown name ->
  /// ConfigError listing the known names (with the file:line of the `model` setting when there is one). Factories
  /// and decorators throw ConfigError for bad or unknown settings.
  std::unique_ptr<NetworkModel> create(const std::string& name, const ModelContext& context) const;
  /// Registered names, sorted.
  std::vector<std::string> names() const;

 private:
  std::unique_ptr<NetworkModel> build(const std::string& name, const ModelContext& context) const;
  std::map<std::string, Factory> factories_;
  std::vector<std::pair<std::string, Decorator>> decorators_;
};

/// Adds "range", "wifi" and the `faults` decorator (skyweave/net/faults.hpp). Each factory reads its settings through its own KeyUse (`model` included) and calls
/// reject_unused() at the end, so a misspelt key is an error.
void register_builtin_network_models(NetworkRegistry& registry);

}  // namespace skyweave::net
