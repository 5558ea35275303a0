#include "skyweave/mavlink/parser.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "skyweave/core/rng.hpp"
#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/crc.hpp"
#include "test_support.hpp"

namespace skyweave::mavlink {
namespace {

using Bytes = std::vector<uint8_t>;

Bytes heartbeat(uint8_t seq, uint32_t custom_mode = 4) {
  Heartbeat hb;
  hb.custom_mode = custom_mode;
  hb.type = 2;
  hb.autopilot = 3;
  return encode(hb, Header{1, 1, seq});
}

Bytes position(uint8_t seq, int32_t lat) {
  GlobalPositionInt g;
  g.time_boot_ms = 1000u + seq;
  g.lat = lat;
  g.lon = 1491652370;
  g.alt = 584000;
  g.hdg = 9000;
  return encode(g, Header{3, 1, seq});
}

// Feeds `bytes` and returns the raw bytes of every frame delivered.
std::vector<Bytes> feed_all(Parser& p, std::span<const uint8_t> bytes) {
  std::vector<Bytes> out;
  p.feed(bytes, [&](const Frame& f) { out.emplace_back(f.bytes().begin(), f.bytes().end()); });
  return out;
}

// Re-checksums a v2 frame after the test edited its header or payload.
void fix_crc(Bytes& f, uint8_t crc_extra) {
  const size_t ck = f.size() - 2;
  uint16_t crc = crc_accumulate(std::span<const uint8_t>(f.data() + 1, ck - 1), kCrcInit);
  crc = crc_accumulate(crc_extra, crc);
  f[ck] = static_cast<uint8_t>(crc & 0xFF);
  f[ck + 1] = static_cast<uint8_t>(crc >> 8);
}

TEST(Parser, ParsesConsecutiveFramesAndFillsFields) {
  Bytes stream = heartbeat(0);
  const Bytes second = position(5, -353632610);
  stream.insert(stream.end(), second.begin(), second.end());

  Parser p;
  std::vector<Frame> frames;
  p.feed(stream, [&](const Frame& f) { frames.push_back(f); });
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].msgid, Heartbeat::kId);
  EXPECT_EQ(frames[1].msgid, GlobalPositionInt::kId);
  EXPECT_EQ(frames[1].sysid, 3);
  EXPECT_EQ(frames[1].seq, 5);
  EXPECT_EQ(frames[1].version, 2);
  EXPECT_FALSE(frames[1].is_signed);
  EXPECT_EQ(Bytes(frames[1].bytes().begin(), frames[1].bytes().end()), second);
  EXPECT_EQ(decode<GlobalPositionInt>(frames[1])->lat, -353632610);
  EXPECT_EQ(p.stats().frames_ok, 2u);
  EXPECT_EQ(p.stats().bytes_dropped, 0u);
  EXPECT_EQ(p.buffered(), 0u);
}

TEST(Parser, TruncatedPayloadIsZeroFilledInFrame) {
  Parser p;
  // fill the parser's payload with a long frame first, then a short one: no stale bytes may remain
  AutopilotVersion av;
  av.capabilities = ~uint64_t{0};
  av.uid2.fill(0xEE);
  Bytes stream = encode(av, Header{});
  const Bytes tiny = encode(MissionItemReached{}, Header{});
  stream.insert(stream.end(), tiny.begin(), tiny.end());
  std::vector<Frame> frames;
  p.feed(stream, [&](const Frame& f) { frames.push_back(f); });
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[1].len, 1);
  for (size_t i = 0; i < frames[1].payload.size(); ++i) ASSERT_EQ(frames[1].payload[i], 0) << i;
}

TEST(Parser, SplitFrameFedOneByteAtATime) {
  Bytes stream;
  for (uint8_t i = 0; i < 5; ++i) {
    const Bytes f = (i % 2 == 0) ? heartbeat(i) : position(i, 100 * i);
    stream.insert(stream.end(), f.begin(), f.end());
  }
  Parser p;
  std::vector<Bytes> got;
  for (uint8_t b : stream) {
    auto part = feed_all(p, std::span<const uint8_t>(&b, 1));
    got.insert(got.end(), part.begin(), part.end());
  }
  ASSERT_EQ(got.size(), 5u);
  Bytes joined;
  for (const auto& f : got) joined.insert(joined.end(), f.begin(), f.end());
  EXPECT_EQ(joined, stream);
  EXPECT_EQ(p.stats().bytes_dropped, 0u);
}

TEST(Parser, CorruptedCrcIsCountedAndNextFrameStillParsed) {
  Bytes bad = position(1, 12345);
  bad[15] ^= 0x40;  // flip a payload bit, checksum now wrong
  const Bytes good = heartbeat(2);
  Bytes stream = bad;
  stream.insert(stream.end(), good.begin(), good.end());

  Parser p;
  const auto got = feed_all(p, stream);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], good);
  EXPECT_EQ(p.stats().crc_errors, 1u);
  EXPECT_EQ(p.stats().frames_ok, 1u);
  EXPECT_EQ(p.stats().bytes_dropped, bad.size());
}

TEST(Parser, RealFrameInsideBogusCandidateIsRecovered) {
  // a fake v2 header claiming a 40-byte COMMAND_LONG payload, immediately followed by a real frame: the fake
  // candidate swallows the real one, fails its CRC and the parser must rescan from the byte after the fake magic
  const Bytes good = heartbeat(9);
  Bytes stream = {0xfd, 40, 0, 0, 0, 1, 1, 76, 0, 0};
  stream.insert(stream.end(), good.begin(), good.end());
  stream.resize(stream.size() + 40, 0x11);  // filler so the fake frame completes

  Parser p;
  const auto got = feed_all(p, stream);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], good);
  EXPECT_EQ(p.stats().crc_errors, 1u);
}

TEST(Parser, Version1Frames) {
  std::array<uint8_t, kMaxFrameBytes> buf;
  Attitude att;
  att.time_boot_ms = 5000;
  att.roll = 0.25f;
  att.yawspeed = -1.5f;
  const size_t n = encode_v1(att, Header{4, 1, 200}, buf);
  ASSERT_EQ(n, 8u + 28u);
  Bytes stream(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n));
  const Bytes v2 = heartbeat(3);
  stream.insert(stream.end(), v2.begin(), v2.end());

  Parser p;
  std::vector<Frame> frames;
  p.feed(stream, [&](const Frame& f) { frames.push_back(f); });
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].version, 1);
  EXPECT_EQ(frames[0].seq, 200);
  EXPECT_EQ(frames[0].sysid, 4);
  EXPECT_EQ(frames[0].msgid, Attitude::kId);
  EXPECT_EQ(frames[0].raw_len, n);
  const auto back = decode<Attitude>(frames[0]);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->roll, 0.25f);
  EXPECT_EQ(back->yawspeed, -1.5f);
  EXPECT_EQ(frames[1].version, 2);
}

TEST(Parser, UnknownIncompatFlagIsDropped) {
  Bytes weird = heartbeat(1);
  weird[2] = 0x02;  // an incompat bit we do not know; checksum fixed so only the flag is wrong
  fix_crc(weird, MessageTraits<Heartbeat>::kCrcExtra);
  const Bytes good = heartbeat(2);
  Bytes stream = weird;
  stream.insert(stream.end(), good.begin(), good.end());

  Parser p;
  const auto got = feed_all(p, stream);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], good);
  EXPECT_EQ(p.stats().bad_incompat_flags, 1u);
  EXPECT_EQ(p.stats().frames_ok, 1u);
}

TEST(Parser, UnknownMessageIdIsCountedAndSkipped) {
  Bytes unknown = heartbeat(1);
  unknown[7] = 0x2C;  // msgid 300 (0x012C): not in skyweave's set
  unknown[8] = 0x01;
  const Bytes good = heartbeat(2);
  Bytes stream = unknown;
  stream.insert(stream.end(), good.begin(), good.end());

  Parser p;
  const auto got = feed_all(p, stream);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], good);
  EXPECT_EQ(p.stats().unknown_msgid, 1u);
  EXPECT_EQ(p.stats().bytes_dropped, unknown.size());
}

TEST(Parser, GarbageWithoutMagicIsDroppedAndCounted) {
  Parser p;
  const Bytes junk(1000, 0x55);
  EXPECT_TRUE(feed_all(p, junk).empty());
  EXPECT_EQ(p.stats().bytes_dropped, 1000u);
  EXPECT_EQ(p.buffered(), 0u);
}

TEST(Parser, PartialFrameWaitsAndResetDiscardsIt) {
  const Bytes f = position(1, 7);
  Parser p;
  EXPECT_TRUE(feed_all(p, std::span<const uint8_t>(f.data(), 15)).empty());
  EXPECT_EQ(p.buffered(), 15u);
  p.reset();
  EXPECT_EQ(p.buffered(), 0u);
  EXPECT_EQ(feed_all(p, f).size(), 1u);
}

TEST(Parser, RandomGarbageNeverCrashes) {
  Rng rng(0xC0FFEE);
  Parser p;
  Bytes chunk;
  size_t total = 0;
  uint64_t delivered = 0;
  while (total < 400000) {
    chunk.resize(1 + rng.below(600));
    for (auto& b : chunk) {
      // bias towards magic bytes and small lengths so many candidates reach deep parser states
      const uint64_t r = rng.below(16);
      b = r == 0 ? kMagicV2 : r == 1 ? kMagicV1 : static_cast<uint8_t>(rng.next_u64());
    }
    total += chunk.size();
    p.feed(chunk, [&](const Frame& f) {
      ++delivered;
      ASSERT_LE(f.raw_len, kMaxFrameBytes);
    });
    ASSERT_LE(p.buffered(), kMaxFrameBytes);
  }
  const auto& s = p.stats();
  EXPECT_EQ(s.frames_ok, delivered);
  EXPECT_GT(s.unknown_msgid + s.crc_errors + s.bad_incompat_flags, 1000u);
  EXPECT_LE(s.bytes_dropped, total);
}

TEST(Parser, ValidFramesInterleavedWithGarbageAreAllRecovered) {
  Rng rng(42);
  Bytes stream;
  std::vector<Bytes> sent;
  std::array<uint8_t, kMaxFrameBytes> buf;
  uint8_t seq = 0;
  while (stream.size() < 200000) {
    // garbage burst (possibly empty), rich in magic bytes
    const size_t garbage = rng.below(300);
    for (size_t i = 0; i < garbage; ++i) {
      const uint64_t r = rng.below(20);
      stream.push_back(r == 0 ? kMagicV2 : r == 1 ? kMagicV1 : static_cast<uint8_t>(rng.next_u64()));
    }
    // one valid frame of a random kind
    size_t n = 0;
    switch (rng.below(4)) {
      case 0: n = encode(test::make_nonzero<GlobalPositionInt>(rng), Header{1, 1, seq++}, buf); break;
      case 1: n = encode(test::make_nonzero<Statustext>(rng), Header{2, 1, seq++}, buf); break;
      case 2: n = encode_v1(test::make_nonzero<CommandLong>(rng), Header{3, 1, seq++}, buf); break;
      default: n = encode(test::make_nonzero<AutopilotVersion>(rng), Header{4, 1, seq++}, buf); break;
    }
    sent.emplace_back(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n));
    stream.insert(stream.end(), sent.back().begin(), sent.back().end());
  }

  // feed in random-sized pieces so frames straddle feed() calls
  Parser p;
  std::vector<Bytes> got;
  size_t pos = 0;
  while (pos < stream.size()) {
    const size_t piece = std::min<size_t>(1 + rng.below(700), stream.size() - pos);
    auto part = feed_all(p, std::span<const uint8_t>(stream.data() + pos, piece));
    got.insert(got.end(), part.begin(), part.end());
    pos += piece;
  }
  // a fake candidate in the last garbage burst may still hold the final real frame, waiting for bytes that would
  // complete it; a frame's worth of filler lets the parser reject the candidate and find the frame
  const Bytes filler(kMaxFrameBytes, 0x00);
  auto tail = feed_all(p, filler);
  got.insert(got.end(), tail.begin(), tail.end());
  ASSERT_GT(sent.size(), 500u);
  for (size_t i = 0; i < std::min(sent.size(), got.size()); ++i) ASSERT_EQ(test::hex(got[i]), test::hex(sent[i])) << "frame " << i;
  ASSERT_EQ(got.size(), sent.size());
}

TEST(Parser, SignedFrameCarriesSignatureBlock) {
  Bytes f = heartbeat(1);
  f[2] = kIncompatFlagSigned;
  fix_crc(f, MessageTraits<Heartbeat>::kCrcExtra);
  for (uint8_t i = 0; i < 13; ++i) f.push_back(static_cast<uint8_t>(0xA0 + i));
  Parser p;
  std::vector<Frame> frames;
  p.feed(f, [&](const Frame& fr) { frames.push_back(fr); });
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_TRUE(frames[0].is_signed);
  EXPECT_EQ(frames[0].raw_len, f.size());
  EXPECT_EQ(frames[0].signature[0], 0xA0);
  EXPECT_EQ(frames[0].signature[12], 0xAC);
}

TEST(Parser, ParseFrameWantsExactlyOneFrame) {
  const Bytes f = heartbeat(1);
  EXPECT_TRUE(parse_frame(f).has_value());
  Bytes two = f;
  two.insert(two.end(), f.begin(), f.end());
  EXPECT_FALSE(parse_frame(two).has_value());
  EXPECT_FALSE(parse_frame(std::span<const uint8_t>(f.data(), f.size() - 1)).has_value());
  Bytes prefixed = {0x00};
  prefixed.insert(prefixed.end(), f.begin(), f.end());
  EXPECT_FALSE(parse_frame(prefixed).has_value());
  EXPECT_FALSE(parse_frame({}).has_value());
}

TEST(Parser, HoldsFrameFindsAWholeValidFrameAnywhere) {
  const Bytes f = heartbeat(1);
  Bytes packed = {0x00, 0xFD, 0x07};  // garbage, then a frame, then another
  packed.insert(packed.end(), f.begin(), f.end());
  packed.insert(packed.end(), f.begin(), f.end());
  EXPECT_TRUE(holds_frame(packed));
  EXPECT_TRUE(holds_frame(f));
  Bytes corrupt = f;
  corrupt[12] ^= 0x40;  // a payload bit: the checksum no longer matches
  EXPECT_FALSE(holds_frame(corrupt));
  EXPECT_FALSE(holds_frame(std::span<const uint8_t>(f.data(), f.size() - 1)));
  const std::string text = "garbage that is not MAVLink";
  EXPECT_FALSE(holds_frame(Bytes(text.begin(), text.end())));
}

}  // namespace
}  // namespace skyweave::mavlink
