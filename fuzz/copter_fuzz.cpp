// libFuzzer target: the built-in flight controller's message handling. Well-formed frames of every known message,
// with arbitrary field values (fuzz/frame_source.hpp), interleaved with raw bytes, arrive on a ground-station link
// while the copter steps at its loop rate. Any exception or abort is a finding: the vehicle must shrug off
// whatever a ground station sends.
#include <cstdint>

#include "frame_source.hpp"
#include "skyweave/autopilot/copter.hpp"

using namespace skyweave;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  autopilot::CopterConfig cfg;
  cfg.home = GeoPoint{43.000755, -78.776023, 180.0};
  autopilot::Copter copter(cfg);
  const auto gcs = copter.open_channel();
  fuzz::FrameSource src({data, size});
  SimTime now;
  const Duration period = Duration::from_seconds(1.0 / cfg.loop_rate_hz);
  while (!src.empty()) {
    const uint8_t op = src.byte();
    if (op < 16) {  // a few raw bytes: garbage between frames
      uint8_t raw[8];
      for (uint8_t& b : raw) b = src.byte();
      copter.receive(gcs, {raw, static_cast<size_t>(op % 8 + 1)});
    } else {
      const auto frame = src.next_frame();
      copter.receive(gcs, frame);
    }
    for (int i = 0; i <= op % 8; ++i) {  // up to 8 loop periods between messages
      copter.step(now);
      now = now + period;
    }
    copter.outbox(gcs).clear();
    copter.events().clear();
  }
  return 0;
}
