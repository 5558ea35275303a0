#include "mode_numbers.hpp"

#include <array>

namespace skyweave::autopilot {

const char* mode_name(uint32_t number) {
  static constexpr std::array<const char*, 29> kNames{
      "STABILIZE", "ACRO",     "ALT_HOLD", "AUTO",     "GUIDED",    "LOITER",   "RTL",      "CIRCLE",
      nullptr,     "LAND",     nullptr,    "DRIFT",    nullptr,     "SPORT",    "FLIP",     "AUTOTUNE",
      "POSHOLD",   "BRAKE",    "THROW",    "AVOID_ADSB", "GUIDED_NOGPS", "SMART_RTL", "FLOWHOLD", "FOLLOW",
      "ZIGZAG",    "SYSTEMID", "AUTOROTATE", "AUTO_RTL", "TURTLE"};
  return number < kNames.size() ? kNames[number] : nullptr;
}

}  // namespace skyweave::autopilot
