#include "skyweave/net/registry.hpp"

#include "skyweave/core/assert.hpp"
#include "skyweave/net/faults.hpp"
#include "skyweave/net/range_model.hpp"
#include "skyweave/net/wifi_model.hpp"

namespace skyweave::net {

void NetworkRegistry::add(std::string name, Factory factory) {
  SKYWEAVE_ASSERT(!factories_.count(name), "network model registered twice");
  SKYWEAVE_ASSERT(static_cast<bool>(factory), "empty network model factory");
  factories_.emplace(std::move(name), std::move(factory));
}

void NetworkRegistry::add_decorator(std::string key, Decorator decorator) {
  for (const auto& [k, d] : decorators_) SKYWEAVE_ASSERT(k != key, "network decorator registered twice");
  SKYWEAVE_ASSERT(static_cast<bool>(decorator), "empty network decorator");
  decorators_.emplace_back(std::move(key), std::move(decorator));
}

namespace {

bool under(const std::string& key, const std::string& prefix) {
  return key == prefix || (key.size() > prefix.size() && key.rfind(prefix, 0) == 0 && key[prefix.size()] == '.');
}

}  // namespace

std::unique_ptr<NetworkModel> NetworkRegistry::create(const std::string& name, const ModelContext& context) const {
  // the model's factory sees none of the decorators' keys (it rejects keys it does not know)
  Settings model_settings(context.settings.context());
  std::vector<const Decorator*> applied;
  for (const auto& [key, value] : context.settings.values()) {
    bool decorated = false;
    for (const auto& [prefix, d] : decorators_) decorated = decorated || under(key, prefix);
    if (!decorated) model_settings.set(key, value.text, value.where);
  }
  for (const auto& [prefix, d] : decorators_)
    for (const auto& [key, value] : context.settings.values())
      if (under(key, prefix)) {
        applied.push_back(&d);
        break;
      }
  auto model = build(name, ModelContext{model_settings, context.streams, context.run_dir});
  for (const Decorator* d : applied) model = (*d)(std::move(model), context.settings);
  return model;
}

std::unique_ptr<NetworkModel> NetworkRegistry::build(const std::string& name, const ModelContext& context) const {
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
  registry.add_decorator(kFaultsKey, [](std::unique_ptr<NetworkModel> model, const Settings& network) {
    return with_faults(std::move(model), fault_schedule_from_settings(network));
  });
}

}  // namespace skyweave::net
