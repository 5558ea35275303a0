// MAVLink codec throughput: encode and parse GLOBAL_POSITION_INT frames (the most frequent telemetry message).
// Items/s reported by Google Benchmark = frames/s.
#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/parser.hpp"

namespace {

using namespace skyweave::mavlink;

GlobalPositionInt sample_position(uint32_t i) {
  GlobalPositionInt g;
  g.time_boot_ms = 1000 + i * 20;
  g.lat = 473977420 + static_cast<int32_t>(i);
  g.lon = 85455940 - static_cast<int32_t>(i);
  g.alt = 488000;
  g.relative_alt = 15000;
  g.vx = 120;
  g.vy = -35;
  g.vz = 4;
  g.hdg = 27000;
  return g;
}

void BM_EncodeGlobalPositionInt(benchmark::State& state) {
  std::array<uint8_t, kMaxFrameBytes> buf;
  GlobalPositionInt g = sample_position(0);
  Header h{1, 1, 0};
  for (auto _ : state) {
    ++g.time_boot_ms;
    ++h.seq;
    benchmark::DoNotOptimize(encode(g, h, buf));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_EncodeGlobalPositionInt);

void BM_SenderToFrameBuffer(benchmark::State& state) {
  Sender sender(1, 1);
  FrameBuffer out;
  const GlobalPositionInt g = sample_position(1);
  constexpr int kPerTick = 1000;
  for (auto _ : state) {
    out.clear();
    for (int i = 0; i < kPerTick; ++i) sender.send(g, out);
    benchmark::DoNotOptimize(out.bytes().data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * kPerTick);
}
BENCHMARK(BM_SenderToFrameBuffer);

void BM_ParseGlobalPositionInt(benchmark::State& state) {
  // a stream of 1000 frames parsed in one feed() per iteration
  std::vector<uint8_t> stream;
  for (uint32_t i = 0; i < 1000; ++i) {
    const auto f = encode(sample_position(i), Header{1, 1, static_cast<uint8_t>(i)});
    stream.insert(stream.end(), f.begin(), f.end());
  }
  Parser parser;
  int64_t frames = 0;
  int64_t lat_sum = 0;
  for (auto _ : state) {
    parser.feed(stream, [&](const Frame& f) {
      ++frames;
      lat_sum += decode<GlobalPositionInt>(f)->lat;
    });
  }
  benchmark::DoNotOptimize(lat_sum);
  state.SetItemsProcessed(frames);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * stream.size()));
}
BENCHMARK(BM_ParseGlobalPositionInt);

}  // namespace
