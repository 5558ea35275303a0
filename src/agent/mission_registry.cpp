#include "skyweave/agent/agent.hpp"

namespace skyweave::agent {

void MissionRegistry::add(std::string name, std::string description, Factory factory) {
  entries_[std::move(name)] = Entry{std::move(description), std::move(factory)};
}

bool MissionRegistry::has(const std::string& name) const { return entries_.count(name) != 0; }

std::unique_ptr<Agent> MissionRegistry::create(const std::string& name, const MissionSetup& setup) const {
  auto it = entries_.find(name);
  if (it == entries_.end()) {
    std::string known;
    for (const auto& [n, e] : entries_) known += (known.empty() ? "" : ", ") + n;
    throw ConfigError("unknown mission '" + name + "' (" + setup.params.context() + "); known missions: " + known);
  }
  return it->second.factory(setup);
}

std::vector<std::pair<std::string, std::string>> MissionRegistry::list() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [n, e] : entries_) out.emplace_back(n, e.description);
  return out;
}

}  // namespace skyweave::agent
