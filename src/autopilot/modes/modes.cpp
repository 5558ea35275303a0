#include "modes/modes.hpp"

#include <array>

#include "skyweave/core/assert.hpp"

namespace skyweave::autopilot {
namespace {

template <class M>
std::unique_ptr<Mode> make(Vehicle& v) {
  return std::make_unique<M>(v);
}

using SM = StandardMode;
constexpr std::array<ModeInfo, 10> kModeTable{{
    {ModeNumber::Stabilize, "STABILIZE", SM::NonStandard, &make<ModeStabilize>},
    {ModeNumber::AltHold, "ALT_HOLD", SM::AltitudeHold, &make<ModeAltHold>},
    {ModeNumber::Auto, "AUTO", SM::Mission, &make<ModeAuto>},
    {ModeNumber::Guided, "GUIDED", SM::NonStandard, &make<ModeGuided>},
    {ModeNumber::Loiter, "LOITER", SM::NonStandard, &make<ModeLoiter>},
    {ModeNumber::Rtl, "RTL", SM::SafeRecovery, &make<ModeRtl>},
    {ModeNumber::Circle, "CIRCLE", SM::Orbit, &make<ModeCircle>},
    {ModeNumber::Land, "LAND", SM::Land, &make<ModeLand>},
    {ModeNumber::PosHold, "POSHOLD", SM::PositionHold, &make<ModePosHold>},
    {ModeNumber::Brake, "BRAKE", SM::NonStandard, &make<ModeBrake>},
}};

}  // namespace

std::span<const ModeInfo> mode_table() { return kModeTable; }

const ModeInfo* find_mode_info(uint32_t number) {
  for (const ModeInfo& info : kModeTable) {
    if (static_cast<uint32_t>(info.number) == number) return &info;
  }
  return nullptr;
}

std::vector<std::unique_ptr<Mode>> make_modes(Vehicle& v) {
  std::vector<std::unique_ptr<Mode>> modes;
  for (const ModeInfo& info : kModeTable) {
    modes.push_back(info.make(v));
    SKYWEAVE_ASSERT(modes.back()->number() == info.number, "mode table row builds a different mode");
  }
  return modes;
}

}  // namespace skyweave::autopilot
