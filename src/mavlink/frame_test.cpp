#include "skyweave/mavlink/frame.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace skyweave::mavlink {
namespace {

TEST(FrameBuffer, AppendIterateClear) {
  FrameBuffer buf;
  EXPECT_TRUE(buf.empty());
  const std::vector<uint8_t> a = {0xfd, 1, 2, 3};
  const std::vector<uint8_t> b = {0xfe, 9};
  buf.append(a);
  buf.append(b);
  EXPECT_FALSE(buf.empty());
  EXPECT_EQ(buf.frame_count(), 2u);
  EXPECT_EQ(buf.bytes().size(), 6u);

  std::vector<std::vector<uint8_t>> seen;
  buf.for_each_frame([&](std::span<const uint8_t> f) { seen.emplace_back(f.begin(), f.end()); });
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0], a);
  EXPECT_EQ(seen[1], b);

  buf.clear();
  EXPECT_TRUE(buf.empty());
  EXPECT_EQ(buf.frame_count(), 0u);
  EXPECT_TRUE(buf.bytes().empty());
  int calls = 0;
  buf.for_each_frame([&](std::span<const uint8_t>) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(Frame, BytesViewsRawPrefix) {
  Frame f;
  f.raw[0] = 0xfd;
  f.raw[1] = 7;
  f.raw_len = 2;
  ASSERT_EQ(f.bytes().size(), 2u);
  EXPECT_EQ(f.bytes()[1], 7);
}

}  // namespace
}  // namespace skyweave::mavlink
