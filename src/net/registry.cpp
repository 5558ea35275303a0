#include "skyweave/net/registry.hpp"

#include "skyweave/core/assert.hpp"
#include "skyweave/net/range_model.hpp"
#include "skyweave/net/wifi_model.hpp"

namespace skyweave::net {

void NetworkRegistry::add(std::string name, Factory factory) {
  SKYWEAVE_ASSERT(!factories_.count(name), "network model registered twice");
  SKYWEAVE_ASSERT(static_cast<bool>(factory), "empty network model factory");
  factories_.emplace(std::move(name), std::move(factory));
}

std::unique_ptr<NetworkModel> NetworkRegistry::create(const std::string& name, const ModelContext& context) const {
  auto it = factories_.find(name);
  if (it == factories_.end()) {
    std::string known;
    for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
    const std::string problem = "unknown network model '" + name + "' (known: " + known + ")";
    if (context.settings.has("model")) context.settings.fail("model", problem);
    throw ConfigError(problem);
  }
  return it->second(context);
}

std::vector<std::string> NetworkRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& [name, factory] : factories_) out.push_back(name);
  return out;
}

void register_builtin_network_models(NetworkRegistry& registry) {
  registry.add("range", [](const ModelContext& ctx) -> std::unique_ptr<NetworkModel> {
    KeyUse use;  // this factory's validation pass
    const Settings settings = ctx.settings.tracked_by(use);
    (void)settings.get_string("model", "");  // chosen by the caller
    const RangeConfig config = range_config_from_settings(settings);
    settings.reject_unused();
    return std::make_unique<RangeModel>(config, ctx.streams);
  });
  registry.add("wifi", [](const ModelContext& ctx) -> std::unique_ptr<NetworkModel> {
    KeyUse use;
    const Settings settings = ctx.settings.tracked_by(use);
    (void)settings.get_string("model", "");
    const WifiConfig config = wifi_config_from_settings(settings);
    settings.reject_unused();
    return make_wifi_model(config, ctx.streams);
  });
}

}  // namespace skyweave::net
