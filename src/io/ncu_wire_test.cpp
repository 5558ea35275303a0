// The NCU wire format: exact bytes of docs/ncu-protocol.md, round trips, and every way a datagram can be malformed
// (each with its reason); random and mutated datagrams never crash the decoder.
#include "skyweave/io/ncu_wire.hpp"

#include <gtest/gtest.h>

#include <random>

namespace skyweave::io {
namespace {

std::vector<uint8_t> payload_of(const std::string& s) { return {s.begin(), s.end()}; }

NcuHeader data_header() {
  NcuHeader h;
  h.kind = NcuHeader::Kind::Data;
  h.src = 0x0102;
  h.dst = 0x0304;
  h.packet_id = 0x1122334455667788ULL;
  h.send_time_ns = -2;  // signed: a clock may start before the sender's epoch
  return h;
}

std::string reason_of(const std::vector<uint8_t>& d) {
  const auto r = decode_ncu(d);
  if (const auto* why = std::get_if<std::string>(&r)) return *why;
  return "decoded";
}

TEST(NcuWire, LaysOutTheHeaderLittleEndian) {
  const auto d = encode_ncu(data_header(), payload_of("hi"));
  const std::vector<uint8_t> expected{
      0x53, 0x57, 0x4E, 0x31,                          // "SWN1"
      1,    0,                                         // version, kind data
      0x02, 0x01, 0x04, 0x03,                          // src, dst
      0,    0,                                         // reserved
      2,    0,    0,    0,                             // payload length
      0x88, 0x77, 0x66, 0x55, 0x44, 0x33, 0x22, 0x11,  // packet id
      0xFE, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF,  // send time -2 ns
      'h',  'i'};
  EXPECT_EQ(d, expected);
}

TEST(NcuWire, MatchesTheExampleInTheProtocolDocument) {
  // docs/ncu-protocol.md: MAV 1 sends "hello" to MAV 2 as its packet 3, 1.5 s after it started
  NcuHeader h;
  h.src = 1;
  h.dst = 2;
  h.packet_id = 3;
  h.send_time_ns = 1'500'000'000;
  const std::vector<uint8_t> expected{0x53, 0x57, 0x4e, 0x31, 0x01, 0x00, 0x01, 0x00, 0x02, 0x00, 0x00,
                                      0x00, 0x05, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x00, 0x00,
                                      0x00, 0x00, 0x00, 0x2f, 0x68, 0x59, 0x00, 0x00, 0x00, 0x00, 0x68,
                                      0x65, 0x6c, 0x6c, 0x6f};
  EXPECT_EQ(encode_ncu(h, payload_of("hello")), expected);
}

TEST(NcuWire, RoundTripsDataAndHello) {
  const auto payload = payload_of(std::string(kNcuMaxPayloadBytes, 'x'));
  const auto r = decode_ncu(encode_ncu(data_header(), payload));
  ASSERT_TRUE(std::holds_alternative<NcuDatagram>(r)) << std::get<std::string>(r);
  const auto& d = std::get<NcuDatagram>(r);
  EXPECT_EQ(d.header.kind, NcuHeader::Kind::Data);
  EXPECT_EQ(d.header.src, 0x0102);
  EXPECT_EQ(d.header.dst, 0x0304);
  EXPECT_EQ(d.header.packet_id, 0x1122334455667788ULL);
  EXPECT_EQ(d.header.send_time_ns, -2);
  EXPECT_EQ(d.payload, payload);

  NcuHeader hello;
  hello.kind = NcuHeader::Kind::Hello;
  hello.src = 7;
  hello.dst = kBroadcastId;
  hello.send_time_ns = 1'000'000'000;
  const auto hd = encode_ncu(hello, {});
  EXPECT_EQ(hd.size(), kNcuHeaderBytes);
  const auto hr = decode_ncu(hd);
  ASSERT_TRUE(std::holds_alternative<NcuDatagram>(hr));
  EXPECT_EQ(std::get<NcuDatagram>(hr).header.kind, NcuHeader::Kind::Hello);
  EXPECT_EQ(std::get<NcuDatagram>(hr).header.dst, kBroadcastId);
  EXPECT_TRUE(std::get<NcuDatagram>(hr).payload.empty());
}

TEST(NcuWire, NamesEveryMalformation) {
  const auto good = encode_ncu(data_header(), payload_of("0123456789"));
  auto with = [&](size_t at, uint8_t v) {
    auto d = good;
    d[at] = v;
    return d;
  };
  EXPECT_EQ(reason_of({}), "short datagram: 0 bytes, the header alone is 32");
  EXPECT_EQ(reason_of(std::vector<uint8_t>(good.begin(), good.begin() + 31)),
            "short datagram: 31 bytes, the header alone is 32");
  EXPECT_EQ(reason_of(with(0, 'X')), "bad magic");
  EXPECT_EQ(reason_of(with(3, '2')), "bad magic");
  EXPECT_EQ(reason_of(with(4, 7)), "version 7 not supported");
  EXPECT_EQ(reason_of(with(5, 2)), "kind 2 unknown");
  EXPECT_EQ(reason_of(with(11, 1)), "reserved bytes 10..11 are 256, not 0");
  EXPECT_EQ(reason_of(with(12, 12)), "length 12 does not match 10 payload bytes");
  auto longer = good;
  longer.push_back(0);
  EXPECT_EQ(reason_of(longer), "length 10 does not match 11 payload bytes");
  auto huge = good;
  huge[12] = 0x71;  // 70001 = 0x11171
  huge[13] = 0x11;
  huge[14] = 0x01;
  EXPECT_EQ(reason_of(huge), "length 70001 exceeds 65000");
  auto from0 = with(6, 0);
  from0[7] = 0;
  EXPECT_EQ(reason_of(from0), "source 0 is not a MAV id (1..65534)");
  auto from_broadcast = with(6, 0xFF);
  from_broadcast[7] = 0xFF;
  EXPECT_EQ(reason_of(from_broadcast), "source 65535 is not a MAV id (1..65534)");
  auto to0 = with(8, 0);
  to0[9] = 0;
  EXPECT_EQ(reason_of(to0), "destination 0 is not a MAV id (1..65534, or 65535 for broadcast)");
  EXPECT_EQ(reason_of(with(5, 1)), "hello with 10 payload bytes (must be empty)");
  EXPECT_EQ(reason_of(good), "decoded");
}

TEST(NcuWire, RandomAndMutatedDatagramsNeverCrash) {
  std::mt19937_64 rng(20261217);  // fixed seed: the same campaign every run
  const auto good = encode_ncu(data_header(), payload_of("payload bytes"));
  size_t decoded = 0;
  for (int i = 0; i < 20000; ++i) {
    std::vector<uint8_t> d;
    if (i % 2 == 0) {
      d.resize(rng() % 80);
      for (auto& b : d) b = static_cast<uint8_t>(rng());
    } else {
      d = good;
      d[rng() % d.size()] = static_cast<uint8_t>(rng());
      if (rng() % 4 == 0) d.resize(rng() % (d.size() + 8));
    }
    const auto r = decode_ncu(d);
    if (const auto* ok = std::get_if<NcuDatagram>(&r)) {
      ++decoded;
      EXPECT_EQ(ok->payload.size() + kNcuHeaderBytes, d.size());
    } else {
      EXPECT_FALSE(std::get<std::string>(r).empty());
    }
  }
  EXPECT_GT(decoded, 0u);  // mutations of the payload or ids still decode
}

}  // namespace
}  // namespace skyweave::io
