// The hot paths must not allocate per frame: encode, Sender::send into a warmed FrameBuffer, Parser::feed, decode.
// Counts calls to the (replaced) global operator new in this test binary.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>
#include <vector>

#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/parser.hpp"

namespace {
size_t g_allocations = 0;
}  // namespace

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace skyweave::mavlink {
namespace {

TEST(Allocation, EncodeSendParseDecodeDoNotAllocatePerFrame) {
  Sender sender(1, 1);
  FrameBuffer out;
  GlobalPositionInt g;
  g.lat = 1;
  // warm-up tick: lets the FrameBuffer reach its working capacity
  for (int i = 0; i < 200; ++i) sender.send(g, out);
  out.clear();

  Parser parser;
  std::array<uint8_t, kMaxFrameBytes> buf;
  int64_t sum = 0;
  const size_t before = g_allocations;
  for (int tick = 0; tick < 10; ++tick) {
    for (int i = 0; i < 200; ++i) {
      g.time_boot_ms = static_cast<uint32_t>(tick * 1000 + i);
      sender.send(g, out);
      sum += static_cast<int64_t>(encode(g, Header{}, buf));
    }
    parser.feed(out.bytes(), [&](const Frame& f) { sum += decode<GlobalPositionInt>(f)->time_boot_ms; });
    out.clear();
  }
  EXPECT_EQ(g_allocations - before, 0u);
  EXPECT_EQ(parser.stats().frames_ok, 2000u);
  EXPECT_GT(sum, 0);
}

}  // namespace
}  // namespace skyweave::mavlink
