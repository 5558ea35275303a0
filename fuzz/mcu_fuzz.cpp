// libFuzzer target: the agent's MCU and its mission and parameter clients reading what a (possibly broken or
// hostile) flight controller sends, while a command, a mission upload, a mission download and a parameter read are
// in flight. Frames come from fuzz/frame_source.hpp, so they pass the checksum and reach every handler.
#include <cstdint>

#include "frame_source.hpp"
#include "skyweave/agent/mcu.hpp"
#include "skyweave/agent/mission_client.hpp"
#include "skyweave/agent/param_client.hpp"

using namespace skyweave;

namespace {
class Discard final : public agent::MavlinkTransport {
 public:
  void write(std::span<const uint8_t>) override {}
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Discard link;
  SimTime now;
  agent::Mcu mcu(link, agent::Mcu::Options{}, [&now] { return now; });
  mcu.arm([](agent::CommandResult) {});
  std::vector<mission::MissionItem> items(3);
  items[1].command = 22;  // NAV_TAKEOFF
  items[2].command = 21;  // NAV_LAND
  mcu.missions().upload_items(items, 0, [](const agent::MissionResult&) {});
  mcu.params().read("WPNAV_SPEED", [](const agent::ParamResult&, const agent::ParamEntry&) {});
  mcu.params().request_list([](const agent::ParamResult&, const std::vector<agent::ParamEntry>&) {});
  fuzz::FrameSource src({data, size});
  while (!src.empty()) {
    const uint8_t op = src.byte();
    const auto frame = src.next_frame();
    mcu.on_bytes(frame);
    now = now + Duration::ms(op % 200);  // time passes: retries and timeouts run too
    mcu.poll();
    if (op == 0xFF) mcu.missions().download([](const agent::MissionResult&, const std::vector<mission::MissionItem>&) {});
  }
  return 0;
}
