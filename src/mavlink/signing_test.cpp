#include "skyweave/mavlink/signing.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "skyweave/mavlink/crc.hpp"
#include "skyweave/mavlink/parser.hpp"
#include "skyweave/mavlink/sha256.hpp"

namespace skyweave::mavlink {
namespace {

SigningKey test_key(uint8_t base = 1) {
  SigningKey k;
  for (size_t i = 0; i < k.secret.size(); ++i) k.secret[i] = static_cast<uint8_t>(base + i);
  return k;
}

constexpr uint64_t kT0 = 123456789012ULL;  // signing units (10 µs since 2015)

Frame signed_heartbeat(const SigningKey& key, uint64_t ts, uint8_t link_id = 3, uint8_t sysid = 1) {
  Heartbeat hb;
  hb.type = 2;
  hb.custom_mode = 5;
  std::array<uint8_t, kMaxFrameBytes> buf;
  const size_t n = encode_signed(hb, Header{sysid, 1, 7}, key, link_id, ts, buf);
  EXPECT_GT(n, 0u);
  const auto f = parse_frame(std::span<const uint8_t>(buf.data(), n));
  EXPECT_TRUE(f.has_value());
  return *f;
}

TEST(Signing, SignedFrameLayout) {
  const SigningKey key = test_key();
  const Frame f = signed_heartbeat(key, kT0);
  EXPECT_TRUE(f.is_signed);
  EXPECT_EQ(f.incompat_flags, kIncompatFlagSigned);
  EXPECT_EQ(f.raw_len, 10u + f.len + 2u + 13u);
  EXPECT_EQ(f.signature[0], 3);  // link id
  uint64_t ts = 0;
  for (int i = 0; i < 6; ++i) ts |= uint64_t{f.signature[1 + i]} << (8 * i);
  EXPECT_EQ(ts, kT0);
  EXPECT_EQ(decode<Heartbeat>(f)->custom_mode, 5u);
}

TEST(Signing, HashCoversKeyMagicHeaderPayloadChecksumLinkAndTimestamp) {
  // spell the hashed bytes out independently of sign_frame: key ‖ frame[0 .. end of timestamp]
  const SigningKey key = test_key();
  const Frame f = signed_heartbeat(key, kT0);
  std::vector<uint8_t> input(key.secret.begin(), key.secret.end());
  input.push_back(0xFD);  // the magic byte is part of the hashed header
  input.insert(input.end(), f.raw.begin() + 1, f.raw.begin() + 10);
  input.insert(input.end(), f.payload.begin(), f.payload.begin() + f.len);
  input.insert(input.end(), f.raw.begin() + 10 + f.len, f.raw.begin() + 12 + f.len);  // checksum
  input.insert(input.end(), f.signature.begin(), f.signature.begin() + 7);           // link id + timestamp
  const auto digest = sha256(input);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(f.signature[7 + i], digest[i]) << i;
}

TEST(Signing, ChecksumCoversSignedFlag) {
  const Frame f = signed_heartbeat(test_key(), kT0);
  uint16_t crc = crc_accumulate(std::span<const uint8_t>(f.raw.data() + 1, 9 + f.len), kCrcInit);
  crc = crc_accumulate(MessageTraits<Heartbeat>::kCrcExtra, crc);
  EXPECT_EQ(f.raw[10 + f.len], crc & 0xFF);
  EXPECT_EQ(f.raw[11 + f.len], crc >> 8);
}

TEST(Signing, RoundTripAcceptsThenRejectsReplay) {
  const SigningKey key = test_key();
  SignatureVerifier v(key);
  const Frame f = signed_heartbeat(key, kT0);
  EXPECT_EQ(v.verify(f, kT0), VerifyResult::Ok);
  EXPECT_EQ(v.last_timestamp(1, 1, 3), kT0);
  EXPECT_EQ(v.verify(f, kT0), VerifyResult::Replayed);
  EXPECT_EQ(v.verify(signed_heartbeat(key, kT0 + 1), kT0), VerifyResult::Ok);
  // an older timestamp on the same stream is a replay too
  EXPECT_EQ(v.verify(signed_heartbeat(key, kT0 - 5), kT0), VerifyResult::Replayed);
  // other link ids / systems are independent streams
  EXPECT_EQ(v.verify(signed_heartbeat(key, kT0, 4), kT0), VerifyResult::Ok);
  EXPECT_EQ(v.verify(signed_heartbeat(key, kT0, 3, 2), kT0), VerifyResult::Ok);
}

TEST(Signing, TamperedPayloadIsRejected) {
  const SigningKey key = test_key();
  Frame f = signed_heartbeat(key, kT0);
  // change a payload byte and fix the CRC, so only the signature can catch it
  f.raw[10] ^= 0x01;
  f.payload[0] ^= 0x01;
  const size_t ck = 10 + f.len;
  uint16_t crc = crc_accumulate(std::span<const uint8_t>(f.raw.data() + 1, ck - 1), kCrcInit);
  crc = crc_accumulate(MessageTraits<Heartbeat>::kCrcExtra, crc);
  f.raw[ck] = static_cast<uint8_t>(crc & 0xFF);
  f.raw[ck + 1] = static_cast<uint8_t>(crc >> 8);
  ASSERT_TRUE(parse_frame(f.bytes()).has_value());
  SignatureVerifier v(key);
  EXPECT_EQ(v.verify(f, kT0), VerifyResult::BadSignature);
  EXPECT_EQ(v.last_timestamp(1, 1, 3), 0u);  // rejection leaves state unchanged
}

TEST(Signing, TamperedTimestampAndWrongKeyAreRejected) {
  const SigningKey key = test_key();
  Frame f = signed_heartbeat(key, kT0);
  Frame later = f;
  later.raw[f.raw_len - 12] ^= 0x10;  // a timestamp byte (replay with a forged newer time)
  later.signature[1] ^= 0x10;
  SignatureVerifier v(key);
  EXPECT_EQ(v.verify(later, kT0), VerifyResult::BadSignature);
  SignatureVerifier other(test_key(99));
  EXPECT_EQ(other.verify(f, kT0), VerifyResult::BadSignature);
}

TEST(Signing, TooOldAndUnsignedFrames) {
  const SigningKey key = test_key();
  SignatureVerifier v(key);
  // more than one minute behind the receiver's clock
  EXPECT_EQ(v.verify(signed_heartbeat(key, kT0), kT0 + kSigningMaxAge10us + 1), VerifyResult::TooOld);
  EXPECT_EQ(v.verify(signed_heartbeat(key, kT0), kT0 + kSigningMaxAge10us), VerifyResult::Ok);
  const auto unsigned_frame = parse_frame(encode(Heartbeat{}, Header{}));
  ASSERT_TRUE(unsigned_frame.has_value());
  EXPECT_EQ(v.verify(*unsigned_frame, kT0), VerifyResult::NotSigned);
}

TEST(Signing, SignFrameRejectsNonV2AndAlreadySigned) {
  const SigningKey key = test_key();
  std::array<uint8_t, kMaxFrameBytes> buf;
  const size_t n1 = encode_v1(Heartbeat{}, Header{}, buf);
  EXPECT_EQ(sign_frame(buf, n1, key, 0, kT0), 0u);
  const size_t n2 = encode(Heartbeat{}, Header{}, buf);
  const size_t signed_len = sign_frame(buf, n2, key, 0, kT0);
  ASSERT_EQ(signed_len, n2 + 13);
  EXPECT_EQ(sign_frame(buf, signed_len, key, 0, kT0), 0u);
}

TEST(Signing, TimestampConversion) {
  EXPECT_EQ(signing_timestamp(1420070400ULL * 1000000), 0u);
  EXPECT_EQ(signing_timestamp(1420070400ULL * 1000000 + 25), 2u);
  EXPECT_EQ(signing_timestamp(1700000000ULL * 1000000), (1700000000ULL - 1420070400ULL) * 100000);
  EXPECT_EQ(signing_timestamp(5), 0u);
  EXPECT_EQ(to_string(VerifyResult::Replayed), "Replayed");
}

}  // namespace
}  // namespace skyweave::mavlink
