#pragma once
#include "skyweave/agent/agent.hpp"

namespace skyweave::agent {
/// "coverage": plan a minimum-energy coverage path (src/planning) or read one, fly it in AUTO at a target speed.
void register_coverage(MissionRegistry& r);
}  // namespace skyweave::agent
