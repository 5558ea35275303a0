// Cost of one Copter::step (400 Hz control + 3x 1200 Hz physics + MAVLink in/out) with the agent channel open and
// the default telemetry profile, while hovering and while flying back and forth between two points 20 m apart.
#include <benchmark/benchmark.h>

#include <cmath>

#include "skyweave/autopilot/copter.hpp"
#include "skyweave/mavlink/codec.hpp"

namespace {

using skyweave::GeoPoint;
using skyweave::SimTime;
using skyweave::autopilot::Copter;
using skyweave::autopilot::CopterConfig;

struct Flyer {
  Copter copter;
  Copter::ChannelId ch;
  skyweave::mavlink::Sender tx{255, 190};
  SimTime now;
  size_t bytes_out = 0;

  Flyer() : copter(config()), ch(copter.open_channel()) {}
  static CopterConfig config() {
    CopterConfig c;
    c.home = GeoPoint{-35.363261, 149.165230, 584.0};
    return c;
  }
  template <class M>
  void send(const M& m) {
    skyweave::mavlink::FrameBuffer fb;
    tx.send(m, fb);
    copter.receive(ch, fb.bytes());
  }
  void command(uint16_t cmd, float p1, float p2, float p7) {
    skyweave::mavlink::CommandLong c;
    c.target_system = 1;
    c.target_component = 1;
    c.command = cmd;
    c.param1 = p1;
    c.param2 = p2;
    c.param7 = p7;
    send(c);
    step();
  }
  void step() {
    now += copter.loop_period();
    copter.step(now);
    auto& ob = copter.outbox(ch);
    bytes_out += ob.bytes().size();
    ob.clear();
    copter.events().clear();
  }
  void go_to(double lat, double lon) {
    skyweave::mavlink::SetPositionTargetGlobalInt t;
    t.target_system = 1;
    t.target_component = 1;
    t.coordinate_frame = 6;
    t.type_mask = 0x0FF8;
    t.lat_int = static_cast<int32_t>(std::llround(lat * 1e7));
    t.lon_int = static_cast<int32_t>(std::llround(lon * 1e7));
    t.alt = 10.0f;
    send(t);
  }
  void take_off() {
    command(176, 1, 4, 0);   // GUIDED
    command(400, 1, 0, 0);   // arm
    command(22, 0, 0, 10);   // takeoff 10 m
    for (int i = 0; i < 400 * 15; ++i) step();
  }
};

void BM_CopterStepHover(benchmark::State& state) {
  Flyer f;
  f.take_off();
  for (auto _ : state) f.step();
  state.counters["telemetry_B_per_step"] =
      static_cast<double>(f.bytes_out) / static_cast<double>(state.iterations() + 400 * 15 + 3);
}
BENCHMARK(BM_CopterStepHover);

void BM_CopterStepGoto(benchmark::State& state) {
  Flyer f;
  f.take_off();
  const double lat0 = -35.363261, lon0 = 149.165230, dlat = 20.0 / 111320.0;
  int64_t n = 0;
  bool north = true;
  for (auto _ : state) {
    // a new target 20 m away every 6 s keeps the vehicle accelerating, cruising and braking
    if (n % (400 * 6) == 0) {
      f.go_to(north ? lat0 + dlat : lat0, lon0);
      north = !north;
    }
    f.step();
    ++n;
  }
}
BENCHMARK(BM_CopterStepGoto);

void BM_CopterConstructAndBoot(benchmark::State& state) {
  for (auto _ : state) {
    Flyer f;
    f.step();
    benchmark::DoNotOptimize(f.bytes_out);
  }
}
BENCHMARK(BM_CopterConstructAndBoot);

}  // namespace
