// Seeded fuzzing of the flight controller's MAVLink handlers: every message type skyweave knows, with random
// payload bytes (so floats include NaN, infinities and huge values), addressed to the vehicle, and commands
// drawn mostly from the ones it implements — sent while it is on the ground, taking off and flying. The
// vehicle must never crash, and its simulated state must stay finite (bad values are refused, not flown).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "copter_test_support.hpp"
#include "skyweave/core/rng.hpp"

namespace skyweave::autopilot {
namespace {

using namespace testing;

constexpr uint16_t kCommands[] = {16, 17, 20, 21, 22, 115, 176, 178, 179, 183, 189, 192, 193, 224,
                                  246, 252, 300, 400, 401, 410, 510, 511, 512, 519, 520};

template <class M>
void fuzz_one(Gcs& g, Rng& rng) {
  std::array<uint8_t, 256> bytes{};
  for (auto& b : bytes) b = static_cast<uint8_t>(rng.below(256));
  M m = mavlink::decode_payload<M>(std::span<const uint8_t>(bytes.data(), bytes.size()));
  if constexpr (requires { m.target_system; }) m.target_system = rng.below(8) == 0 ? 0 : 1;
  if constexpr (requires { m.target_component; }) m.target_component = rng.below(8) == 0 ? 0 : 1;
  if constexpr (requires { m.command; }) {
    if (rng.below(4) != 0) m.command = kCommands[rng.below(std::size(kCommands))];
  }
  if constexpr (std::is_same_v<M, mavlink::SetMode>) {
    m.custom_mode = static_cast<uint32_t>(rng.below(30));
  }
  g.send(m);
}

bool finite_state(const VehicleTruth& t) {
  return t.position_ned_m.allFinite() && t.velocity_ned_m_s.allFinite() && std::isfinite(t.roll_rad) &&
         std::isfinite(t.pitch_rad) && std::isfinite(t.yaw_rad);
}

void fuzz_phase(Gcs& g, Rng& rng, int messages) {
  for (int i = 0; i < messages; ++i) {
    const size_t pick = rng.below(mavlink::kMessageCount);
    size_t k = 0;
    mavlink::for_each_message_type([&](auto t) {
      using M = typename decltype(t)::type;
      if (k++ == pick) fuzz_one<M>(g, rng);
    });
    for (int s = 0; s < 4; ++s) g.step();
    ASSERT_TRUE(finite_state(g.copter.truth())) << "after message " << i << " (type index " << pick << ")";
  }
}

int scale() {
  const char* s = std::getenv("SKYWEAVE_FUZZ_SCALE");
  return s ? std::max(1, std::atoi(s)) : 1;
}

TEST(MessageFuzz, GroundTakeoffAndFlightSurviveRandomMessages) {
  for (int round = 0; round < scale(); ++round) {
    Rng rng = RngStreams(11 + static_cast<uint64_t>(round)).derive("fuzz/autopilot");
    Gcs g;
    fuzz_phase(g, rng, 1500);  // on the ground (random arms, mode changes, uploads, parameter sets ...)
    Gcs flying;
    flying.take_off_guided(5.0f);
    fuzz_phase(flying, rng, 1500);
    // it is still a working flight controller afterwards
    flying.run(1.0);
    EXPECT_TRUE(finite_state(flying.copter.truth()));
  }
}

}  // namespace
}  // namespace skyweave::autopilot
