#pragma once
// Typed access to the vehicle's mode table for the services that drive one mode's own API (guided targets,
// AUTO's mission cursor): looked up by mode number, never held as a raw pointer.
#include "mode_numbers.hpp"
#include "modes/mode.hpp"
#include "vehicle.hpp"

namespace skyweave::autopilot {

/// The vehicle's mode `number` as M, or nullptr if it has none of that type.
template <class M>
M* find_mode_as(Vehicle& v, ModeNumber number) {
  return dynamic_cast<M*>(v.find_mode(static_cast<uint32_t>(number)));
}

/// The mode `number` as M if it is the current mode, else nullptr.
template <class M>
M* active_mode_as(Vehicle& v, ModeNumber number) {
  M* m = find_mode_as<M>(v, number);
  return m != nullptr && static_cast<Mode*>(m) == &v.mode() ? m : nullptr;
}

}  // namespace skyweave::autopilot
