#include "skyweave/mavlink/tlog.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <vector>

#include "skyweave/core/settings.hpp"
#include "skyweave/mavlink/codec.hpp"

namespace skyweave::mavlink {
namespace {

std::string temp_path(const char* name) { return testing::TempDir() + "skyweave_mavlink_" + name; }

std::vector<uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Tlog, WriteThenReadBack) {
  const std::string path = temp_path("roundtrip.tlog");
  const auto hb = encode(Heartbeat{}, Header{1, 1, 0});
  GlobalPositionInt g;
  g.lat = 473977420;
  const auto pos = encode(g, Header{1, 1, 1});
  std::array<uint8_t, kMaxFrameBytes> v1;
  const size_t n1 = encode_v1(Attitude{}, Header{2, 1, 9}, v1);
  const uint64_t t0 = 1700000000123456ULL;
  {
    TlogWriter w(path);
    w.write(t0, hb);
    w.write(t0 + 20000, pos);
    w.write(t0 + 40000, std::span<const uint8_t>(v1.data(), n1));
    w.flush();
  }

  // file layout: big-endian timestamp then the frame, no header
  const auto bytes = read_file(path);
  ASSERT_EQ(bytes.size(), 8 + hb.size() + 8 + pos.size() + 8 + n1);
  const std::vector<uint8_t> stamp(bytes.begin(), bytes.begin() + 8);
  EXPECT_EQ(stamp, (std::vector<uint8_t>{0x00, 0x06, 0x0a, 0x24, 0x18, 0x20, 0x22, 0x40}));  // 1700000000123456
  EXPECT_EQ(bytes[8], 0xfd);

  TlogReader r(path);
  auto a = r.next();
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->unix_us, t0);
  EXPECT_EQ(a->frame, hb);
  auto b = r.next();
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->unix_us, t0 + 20000);
  EXPECT_EQ(b->frame, pos);
  auto c = r.next();
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->frame, std::vector<uint8_t>(v1.begin(), v1.begin() + static_cast<std::ptrdiff_t>(n1)));
  EXPECT_FALSE(r.next().has_value());
  EXPECT_EQ(r.bytes_skipped(), 0u);
  std::remove(path.c_str());
}

TEST(Tlog, ReaderResyncsAfterDamage) {
  const std::string path = temp_path("damaged.tlog");
  const auto hb = encode(Heartbeat{}, Header{});
  const uint64_t t0 = 1700000000000000ULL;
  {
    TlogWriter w(path);
    w.write(t0, hb);
    w.write(t0 + 1000, hb);
    w.write(t0 + 2000, hb);
  }
  // damage: drop 5 bytes from the middle record's timestamp
  auto bytes = read_file(path);
  const size_t rec = 8 + hb.size();
  bytes.erase(bytes.begin() + static_cast<std::ptrdiff_t>(rec), bytes.begin() + static_cast<std::ptrdiff_t>(rec + 5));
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }
  TlogReader r(path);
  auto a = r.next();
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->unix_us, t0);
  auto c = r.next();
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->unix_us, t0 + 2000);
  EXPECT_EQ(c->frame, hb);
  EXPECT_FALSE(r.next().has_value());
  EXPECT_GT(r.bytes_skipped(), 0u);
  std::remove(path.c_str());
}

TEST(Tlog, UnopenablePathThrowsConfigError) {
  EXPECT_THROW(TlogWriter("/nonexistent-dir/x.tlog"), ConfigError);
  EXPECT_THROW(TlogReader("/nonexistent-dir/x.tlog"), ConfigError);
}

}  // namespace
}  // namespace skyweave::mavlink
