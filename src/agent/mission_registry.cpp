#include "skyweave/agent/agent.hpp"

namespace skyweave::agent {

void MissionRegistry::add(std::string name, std::string description, ParamSpecs params, Factory factory) {
  entries_[std::move(name)] = Entry{std::move(description), std::move(params), std::move(factory)};
}

void MissionRegistry::add(std::string name, std::string description, Factory factory) {
  entries_[std::move(name)] = Entry{std::move(description), std::nullopt, std::move(factory)};
}

bool MissionRegistry::has(const std::string& name) const { return entries_.count(name) != 0; }

std::unique_ptr<Agent> MissionRegistry::create(const std::string& name, const MissionSetup& setup) const {
  auto it = entries_.find(name);
  if (it == entries_.end()) {
    std::string known;
    for (const auto& [n, e] : entries_) known += (known.empty() ? "" : ", ") + n;
    throw ConfigError("unknown mission '" + name + "' (" + setup.params.context() + "); known missions: " + known);
  }
  auto agent = it->second.factory(setup);
  // after the factory, so a bad value of a declared key is reported before a misspelt key (as reject_unused)
  if (it->second.params) it->second.params->reject_undeclared(setup.params);
  return agent;
}

std::vector<std::pair<std::string, std::string>> MissionRegistry::list() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [n, e] : entries_) out.emplace_back(n, e.description);
  return out;
}

const ParamSpecs* MissionRegistry::params(const std::string& name) const {
  const auto it = entries_.find(name);
  return it == entries_.end() || !it->second.params ? nullptr : &*it->second.params;
}

}  // namespace skyweave::agent
