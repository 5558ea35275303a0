#include "fc_signing.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/messages.hpp"
#include "skyweave/mavlink/parser.hpp"

namespace skyweave::companion {
namespace {

constexpr uint64_t kNowUs = 1'790'000'000'000'000ULL;  // late 2026, Unix microseconds

mavlink::SigningKey key(uint8_t base) {
  mavlink::SigningKey k;
  for (size_t i = 0; i < k.secret.size(); ++i) k.secret[i] = static_cast<uint8_t>(base + i);
  return k;
}

std::vector<uint8_t> heartbeat_bytes(uint8_t sysid) {
  mavlink::Heartbeat hb;
  hb.type = 2;
  std::array<uint8_t, mavlink::kMaxFrameBytes> buf{};
  const size_t n = mavlink::encode(hb, mavlink::Header{sysid, 1, 0}, buf);
  return {buf.begin(), buf.begin() + n};
}

/// A frame as the flight controller sends it, signed with `k` at `unix_us`.
mavlink::Frame from_fc(const mavlink::SigningKey& k, uint64_t unix_us) {
  mavlink::Heartbeat hb;
  std::array<uint8_t, mavlink::kMaxFrameBytes> buf{};
  const size_t n = mavlink::encode_signed(hb, mavlink::Header{1, 1, 0}, k, 0, mavlink::signing_timestamp(unix_us), buf);
  return *mavlink::parse_frame(std::span<const uint8_t>(buf.data(), n));
}

mavlink::Frame unsigned_frame(const auto& msg) {
  std::array<uint8_t, mavlink::kMaxFrameBytes> buf{};
  const size_t n = mavlink::encode(msg, mavlink::Header{1, 1, 0}, buf);
  return *mavlink::parse_frame(std::span<const uint8_t>(buf.data(), n));
}

TEST(FcSigning, WhatItSendsVerifiesWithTheKeyAndTimestampsIncrease) {
  FcSigning s(key(1), 1);
  mavlink::SignatureVerifier fc(key(1));
  const auto hb = heartbeat_bytes(1);
  for (int i = 0; i < 3; ++i) {  // three frames in the same microsecond: each newer than the last
    const auto out = s.sign(hb, kNowUs);
    ASSERT_FALSE(out.empty());
    const auto f = mavlink::parse_frame(out);
    ASSERT_TRUE(f && f->is_signed);
    EXPECT_EQ(fc.verify(*f, mavlink::signing_timestamp(kNowUs)), mavlink::VerifyResult::Ok) << i;
  }
  EXPECT_EQ(s.stats().signed_sent, 3u);
  mavlink::SignatureVerifier other(key(2));
  const auto f = mavlink::parse_frame(s.sign(hb, kNowUs));
  EXPECT_EQ(other.verify(*f, mavlink::signing_timestamp(kNowUs)), mavlink::VerifyResult::BadSignature);
}

TEST(FcSigning, OnlyValidlySignedFramesFromTheFlightControllerPass) {
  FcSigning s(key(1), 1);
  EXPECT_TRUE(s.accept(from_fc(key(1), kNowUs), kNowUs));
  EXPECT_FALSE(s.accept(from_fc(key(1), kNowUs), kNowUs)) << "the same timestamp again is a replay";
  EXPECT_FALSE(s.accept(from_fc(key(9), kNowUs + 10), kNowUs)) << "another key";
  EXPECT_FALSE(s.accept(unsigned_frame(mavlink::Heartbeat{}), kNowUs));
  EXPECT_TRUE(s.accept(unsigned_frame(mavlink::RadioStatus{}), kNowUs)) << "radios do not sign RADIO_STATUS";
  const FcSigningStats& st = s.stats();
  EXPECT_EQ(st.accepted, 1u);
  EXPECT_EQ(st.replayed, 1u);
  EXPECT_EQ(st.bad_signature, 1u);
  EXPECT_EQ(st.unsigned_dropped, 1u);
  EXPECT_EQ(st.dropped(), 3u);
  FcSigning fresh(key(1), 1);  // a stream not heard before, two minutes behind the clock
  EXPECT_FALSE(fresh.accept(from_fc(key(1), kNowUs - 120'000'000), kNowUs));
  EXPECT_EQ(fresh.stats().too_old, 1u);
}

TEST(FcSigning, BytesThatAreNotAnUnsignedV2FrameAreNotSent) {
  FcSigning s(key(1), 1);
  const auto once = s.sign(heartbeat_bytes(1), kNowUs);
  const std::vector<uint8_t> already(once.begin(), once.end());
  EXPECT_TRUE(s.sign(already, kNowUs).empty());
  EXPECT_TRUE(s.sign(std::vector<uint8_t>{0xFD, 1, 2}, kNowUs).empty());
}

}  // namespace
}  // namespace skyweave::companion
