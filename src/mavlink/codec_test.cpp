#include "skyweave/mavlink/codec.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "skyweave/mavlink/enums.hpp"
#include "skyweave/mavlink/parser.hpp"
#include "test_support.hpp"

namespace skyweave::mavlink {
namespace {

using test::hex;

std::vector<uint8_t> concat(std::initializer_list<std::vector<uint8_t>> parts) {
  std::vector<uint8_t> out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

// ---- test vectors: frames from an independent encoder, cross-checked with pymavlink's generated code ----

TEST(Codec, HeartbeatTestVector) {
  Heartbeat hb;
  hb.custom_mode = 0;
  hb.type = to_wire(MavType::Quadrotor);
  hb.autopilot = to_wire(MavAutopilot::Ardupilotmega);
  hb.base_mode = 81;
  hb.system_status = to_wire(MavState::Standby);
  hb.mavlink_version = 3;
  const std::vector<uint8_t> expected = {0xfd, 0x09, 0x00, 0x00, 0x00, 0x01, 0x01, 0x00, 0x00, 0x00, 0x00,
                                         0x00, 0x00, 0x00, 0x02, 0x03, 0x51, 0x03, 0x03, 0xe2, 0x92};
  EXPECT_EQ(hex(encode(hb, Header{1, 1, 0})), hex(expected));
}

TEST(Codec, CommandLongArmTestVector) {
  CommandLong cl;
  cl.target_system = 1;
  cl.target_component = 1;
  cl.command = to_wire(MavCmd::ComponentArmDisarm);
  cl.param1 = 1.0f;
  const std::vector<uint8_t> expected =
      concat({{0xfd, 0x20, 0x00, 0x00, 0x01, 0x01, 0x01, 0x4c, 0x00, 0x00, 0x00, 0x00, 0x80, 0x3f},
              std::vector<uint8_t>(24, 0x00),
              {0x90, 0x01, 0x01, 0x01, 0xd5, 0xb9}});
  const auto frame = encode(cl, Header{1, 1, 1});
  EXPECT_EQ(hex(frame), hex(expected));
  EXPECT_EQ(frame[1], 32);  // 33-byte payload truncated: confirmation = 0 dropped
}

TEST(Codec, CommandAckTestVector) {
  CommandAck ack;
  ack.command = 400;
  ack.result = to_wire(MavResult::Accepted);
  ack.target_system = 255;
  ack.target_component = 190;
  const std::vector<uint8_t> expected = {0xfd, 0x0a, 0x00, 0x00, 0x02, 0x01, 0x01, 0x4d, 0x00, 0x00, 0x90, 0x01,
                                         0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xff, 0xbe, 0x74, 0x73};
  EXPECT_EQ(hex(encode(ack, Header{1, 1, 2})), hex(expected));
}

// ---- truncation, zero fill, extra bytes ----

TEST(Codec, AllZeroPayloadKeepsOneByte) {
  const auto frame = encode(MissionItemReached{}, Header{});
  EXPECT_EQ(frame[1], 1);
  EXPECT_EQ(frame.size(), 12u + 1u);
  const auto parsed = parse_frame(frame);
  ASSERT_TRUE(parsed.has_value());
  EXPECT_EQ(decode<MissionItemReached>(*parsed)->seq, 0);
}

TEST(Codec, TruncationStopsAtLastNonZeroByte) {
  SysStatus s;
  s.load = 500;  // offset 12..13, everything after is zero
  const auto frame = encode(s, Header{});
  EXPECT_EQ(frame[1], 14);
  const auto parsed = parse_frame(frame);
  ASSERT_TRUE(parsed.has_value());
  const auto back = decode<SysStatus>(*parsed);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->load, 500);
  EXPECT_EQ(back->voltage_battery, 0);
  EXPECT_EQ(back->onboard_control_sensors_health_extended, 0u);
}

TEST(Codec, DecodeZeroFillsShortAndIgnoresExtraPayload) {
  GlobalPositionInt g;
  g.time_boot_ms = 0x01020304;
  g.lat = -353632610;
  g.hdg = 0xBEEF;
  std::array<uint8_t, 28> full{};
  detail::pack(g, full.data());

  // a payload longer than ours (a newer extension) decodes the known part
  std::vector<uint8_t> longer(full.begin(), full.end());
  longer.insert(longer.end(), {0xAA, 0xBB, 0xCC});
  const auto from_longer = decode_payload<GlobalPositionInt>(longer);
  EXPECT_TRUE(test::same_fields(from_longer, g));

  // a short payload: missing bytes are zero
  const auto from_short = decode_payload<GlobalPositionInt>(std::span<const uint8_t>(full.data(), 8));
  EXPECT_EQ(from_short.time_boot_ms, 0x01020304u);
  EXPECT_EQ(from_short.lat, -353632610);
  EXPECT_EQ(from_short.lon, 0);
  EXPECT_EQ(from_short.hdg, 0);
}

TEST(Codec, DecodeRejectsOtherMessageId) {
  const auto parsed = parse_frame(encode(Heartbeat{}, Header{}));
  ASSERT_TRUE(parsed.has_value());
  EXPECT_FALSE(decode<SysStatus>(*parsed).has_value());
  EXPECT_TRUE(decode<Heartbeat>(*parsed).has_value());
}

TEST(Codec, LittleEndianFieldBytes) {
  Ping p;
  p.time_usec = 0x0102030405060708ULL;
  p.seq = 0xA1B2C3D4;
  p.target_system = 7;
  p.target_component = 9;
  const auto f = encode(p, Header{});
  const std::vector<uint8_t> payload(f.begin() + 10, f.end() - 2);
  EXPECT_EQ(hex(payload), "08 07 06 05 04 03 02 01 d4 c3 b2 a1 07 09");
}

// ---- round trip of every message ----

template <class M>
void expect_round_trip(Rng& rng) {
  SCOPED_TRACE(M::kName);
  const M msg = test::make_nonzero<M>(rng);
  const Header h{42, 190, 77};
  std::array<uint8_t, kMaxFrameBytes> buf;
  const size_t n = encode(msg, h, buf);
  // every field non-zero, so nothing may be truncated
  EXPECT_EQ(n, 12u + MessageTraits<M>::kFullLen);

  const auto parsed = parse_frame(std::span<const uint8_t>(buf.data(), n));
  ASSERT_TRUE(parsed.has_value());
  EXPECT_EQ(parsed->version, 2);
  EXPECT_EQ(parsed->msgid, M::kId);
  EXPECT_EQ(parsed->sysid, 42);
  EXPECT_EQ(parsed->compid, 190);
  EXPECT_EQ(parsed->seq, 77);
  const auto back = decode<M>(*parsed);
  ASSERT_TRUE(back.has_value());
  EXPECT_TRUE(test::same_fields(*back, msg));

  // visit() finds the same type
  bool visited = false;
  EXPECT_TRUE(visit(*parsed, [&](const auto& m) {
    using V = std::remove_cvref_t<decltype(m)>;
    if constexpr (std::is_same_v<V, M>) visited = test::same_fields(m, msg);
  }));
  EXPECT_TRUE(visited);

  // v1 (8-bit ids only): base fields survive, extensions arrive as zero
  if constexpr (M::kId <= 255) {
    const size_t n1 = encode_v1(msg, h, buf);
    EXPECT_EQ(n1, 8u + MessageTraits<M>::kBaseLen);
    EXPECT_EQ(buf[0], kMagicV1);
    const auto p1 = parse_frame(std::span<const uint8_t>(buf.data(), n1));
    ASSERT_TRUE(p1.has_value());
    EXPECT_EQ(p1->version, 1);
    const auto b1 = decode<M>(*p1);
    ASSERT_TRUE(b1.has_value());
    EXPECT_TRUE(test::same_fields(*b1, msg, /*with_extensions=*/false));
    EXPECT_TRUE(test::extensions_zero(*b1));
  }
}

TEST(Codec, EveryMessageRoundTripsWithAllFieldsNonZero) {
  Rng rng(20240601);
  for_each_message_type([&](auto type) { expect_round_trip<typename decltype(type)::type>(rng); });
}

TEST(Codec, VisitReturnsFalseForUnknownId) {
  Frame f;
  f.msgid = 9999;
  EXPECT_FALSE(visit(f, [](const auto&) { FAIL(); }));
}

// ---- Sender ----

TEST(Codec, SenderNumbersFramesAndWraps) {
  Sender sender(7, 1);
  FrameBuffer out;
  for (int i = 0; i < 300; ++i) sender.send(Heartbeat{}, out);
  EXPECT_EQ(out.frame_count(), 300u);
  EXPECT_EQ(sender.next_seq(), 300 % 256);
  Parser parser;
  int i = 0;
  parser.feed(out.bytes(), [&](const Frame& f) {
    EXPECT_EQ(f.seq, i % 256);
    EXPECT_EQ(f.sysid, 7);
    EXPECT_EQ(f.compid, 1);
    ++i;
  });
  EXPECT_EQ(i, 300);
}

TEST(Enums, ToStringAndFlags) {
  EXPECT_EQ(to_string(MavResult::TemporarilyRejected), "TemporarilyRejected");
  EXPECT_EQ(to_string(static_cast<MavResult>(200)), "unknown");
  EXPECT_EQ(to_wire(MavCmd::NavTakeoff), 22);
  EXPECT_EQ(to_wire(MavFrame::GlobalRelativeAltInt), 6);
  const uint8_t base_mode = to_wire(MavModeFlag::SafetyArmed | MavModeFlag::CustomModeEnabled);
  EXPECT_EQ(base_mode, 129);
  EXPECT_TRUE(has_flag(base_mode, MavModeFlag::SafetyArmed));
  EXPECT_FALSE(has_flag(base_mode, MavModeFlag::Guided));
  EXPECT_EQ(to_wire(MavSysStatusSensor::ExtensionUsed), 0x80000000u);
}

}  // namespace
}  // namespace skyweave::mavlink
