// libFuzzer target: ArduPilot .parm files ("NAME VALUE", "NAME,VALUE", '#' comments). Bad text is a ConfigError
// naming its line; every parameter that reads has a finite value and an ArduPilot-style name.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "skyweave/core/settings.hpp"
#include "skyweave/engine/scenario.hpp"

using namespace skyweave;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    for (const auto& [name, value] : engine::parse_parm_text(text, "fuzz.parm"))
      if (name.empty() || !std::isfinite(value)) std::abort();
  } catch (const ConfigError&) {
  }
  return 0;
}
