// libFuzzer target: QGroundControl .plan (JSON) and QGC WPL 110 .waypoints readers. Bad text is a ConfigError;
// a plan that reads must write back and read again to the same number of items.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "skyweave/core/settings.hpp"
#include "skyweave/mission/mission_files.hpp"

using namespace skyweave;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  mission::MissionPlan plan;
  try {
    plan = mission::parse_mission_text(text, "fuzz.plan");
  } catch (const ConfigError&) {
    return 0;
  }
  try {
    const mission::MissionPlan again = mission::parse_mission_text(mission::format_qgc_plan(plan), "again.plan");
    if (again.items.size() != plan.items.size()) std::abort();
  } catch (const ConfigError&) {
    std::abort();  // skyweave wrote a plan it cannot read
  }
  return 0;
}
