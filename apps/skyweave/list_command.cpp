#include "list_command.hpp"

#include <cstdio>
#include <iostream>

#include "registries.hpp"

namespace skyweave::apps {
namespace {

std::string with_unit(const std::string& value, const agent::ParamSpec& p) {
  return p.unit.empty() || p.required ? value : value + " " + p.unit;
}

void print_params_text(const agent::ParamSpecs* params) {
  if (params == nullptr) {
    std::printf("      (parameters not declared)\n");
    return;
  }
  if (params->empty()) std::printf("      (no parameters)\n");
  for (const auto& p : params->specs()) {
    const std::string range = p.range_text().empty() ? "" : " [" + p.range_text() + "]";
    std::printf("      %-20s %-8s %s%s  %s\n", p.name.c_str(), p.type_name().c_str(),
                with_unit(p.default_text(), p).c_str(), range.c_str(), p.help.c_str());
  }
}

void print_text(const Registries& reg) {
  std::printf("missions:\n");
  for (const auto& [name, desc] : reg.missions.list()) {
    std::printf("  %-22s %s\n", name.c_str(), desc.c_str());
    print_params_text(reg.missions.params(name));
  }
  std::printf("network models:\n");
  for (const auto& name : reg.networks.names()) std::printf("  %s\n", name.c_str());
}

std::string code(const std::string& s) { return s.empty() ? "" : "`" + s + "`"; }

/// One table per mission; README.md's "Built-in missions" section holds exactly this (tests/cli checks).
void print_markdown(const Registries& reg) {
  bool first = true;
  for (const auto& [name, desc] : reg.missions.list()) {
    const agent::ParamSpecs* params = reg.missions.params(name);
    std::printf("%s**`%s`** parameters:\n\n", first ? "" : "\n", name.c_str());
    first = false;
    if (params == nullptr || params->empty()) {
      std::printf("%s\n", params == nullptr ? "(not declared)" : "(none)");
      continue;
    }
    std::printf("| parameter | type | default | range | meaning |\n|---|---|---|---|---|\n");
    for (const auto& p : params->specs()) {
      std::printf("| `%s` | %s | %s | %s | %s |\n", p.name.c_str(), p.type_name().c_str(),
                  p.required ? "(required)" : code(with_unit(p.default_text(), p)).c_str(), p.range_text().c_str(),
                  p.help.c_str());
    }
  }
}

}  // namespace

int list_registered(const std::vector<std::string>& missions, bool markdown) {
  try {
    Registries reg = make_registries();
    std::vector<MissionLibrarySpec> libraries;
    for (const auto& path : missions) libraries.push_back({path, "--missions"});
    load_mission_libraries(reg, libraries);
    if (markdown) {
      print_markdown(reg);
    } else {
      print_text(reg);
    }
    return 0;
  } catch (const ConfigError& e) {
    std::cerr << "skyweave: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace skyweave::apps
