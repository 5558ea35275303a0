#pragma once
// Pushes the parameter table into the controllers and the SI cache. Called whenever a parameter changed, so a
// PARAM_SET takes effect in the next loop period.
#include "control/control_stack.hpp"
#include "params.hpp"

namespace skyweave::autopilot {

struct Tunables;

void apply_params(const Params& p, ControlStack& stack, Tunables& tun);

}  // namespace skyweave::autopilot
