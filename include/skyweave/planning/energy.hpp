#pragma once
// The planner's cost model is the paper's linear energy model (skyweave/core/linear_energy.hpp), shared with the
// engine, which reports its prediction for each flown path in summary.json.
#include "skyweave/core/linear_energy.hpp"

namespace skyweave::planning {

using EnergyModel = LinearEnergyModel;

}  // namespace skyweave::planning
