// MAVLink 2 signing on the Copter's channels: a ground-station channel that requires signatures next to the
// agent's channel (the harness's own, which does not), driven only through MAVLink frames.
#include <gtest/gtest.h>

#include <array>
#include <optional>
#include <vector>

#include "skyweave/mavlink/enums.hpp"
#include "copter_test_support.hpp"
#include "skyweave/autopilot/copter.hpp"
#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/parser.hpp"
#include "skyweave/mavlink/signing.hpp"

namespace skyweave::autopilot {
namespace {

using namespace testing;

constexpr uint16_t kArmDisarm = mavlink::to_wire(mavlink::MavCmd::ComponentArmDisarm);
constexpr uint16_t kDoSetMode = mavlink::to_wire(mavlink::MavCmd::DoSetMode);
constexpr uint8_t kLinkId = 3;

mavlink::SigningKey key_of(uint8_t fill) {
  mavlink::SigningKey k;
  for (size_t i = 0; i < k.secret.size(); ++i) k.secret[i] = static_cast<uint8_t>(fill + 7 * i);
  return k;
}
const mavlink::SigningKey kKey = key_of(0x11);

CopterConfig keyed_config() {
  CopterConfig c = Gcs::make_config();
  c.signing_key = kKey.secret;
  return c;
}

/// The vehicle's signing clock at simulated time `t` (10 µs units since 2015-01-01).
uint64_t sim_timestamp(SimTime t) { return mavlink::signing_timestamp(kSimEpochUnixUs + t.micros()); }

mavlink::CommandLong command_long(uint16_t cmd, float p1, float p2 = 0) {
  mavlink::CommandLong c;
  c.target_system = 1;
  c.target_component = 1;
  c.command = cmd;
  c.param1 = p1;
  c.param2 = p2;
  return c;
}

/// A ground station on its own channel of the harness's Copter; Gcs `g` drives time and owns the agent-like channel.
struct SignedGcs {
  Gcs& g;
  Copter::ChannelId ch;
  uint8_t seq = 0;
  std::vector<mavlink::Frame> frames;  // every frame received on this channel
  std::vector<uint8_t> last_sent;      // bytes of the last frame sent (for replays)

  SignedGcs(Gcs& gcs, ChannelOptions o) : g(gcs), ch(gcs.copter.open_channel(o)) {}

  template <class M>
  void send_unsigned(const M& m) {
    std::array<uint8_t, mavlink::kMaxFrameBytes> buf{};
    const size_t n = mavlink::encode(m, mavlink::Header{255, 190, seq++}, buf);
    send_raw(std::span<const uint8_t>(buf.data(), n));
  }
  /// Signed with `key` and `ts` (default: the vehicle's current clock plus 1 s, like a GCS slightly ahead).
  template <class M>
  void send_signed(const M& m, const mavlink::SigningKey& key = kKey, std::optional<uint64_t> ts = {},
                   uint8_t link_id = kLinkId) {
    std::array<uint8_t, mavlink::kMaxFrameBytes> buf{};
    const uint64_t stamp = ts.value_or(sim_timestamp(g.now) + 100000);
    const size_t n = mavlink::encode_signed(m, mavlink::Header{255, 190, seq++}, key, link_id, stamp, buf);
    ASSERT_GT(n, 0u);
    send_raw(std::span<const uint8_t>(buf.data(), n));
  }
  void send_raw(std::span<const uint8_t> bytes) {
    last_sent.assign(bytes.begin(), bytes.end());
    g.copter.receive(ch, bytes);
  }
  void step() {
    g.step();
    mavlink::FrameBuffer& ob = g.copter.outbox(ch);
    rx.feed(ob.bytes(), [&](const mavlink::Frame& f) { frames.push_back(f); });
    ob.clear();
  }
  void run(double seconds) {
    const int n = static_cast<int>(seconds / g.copter.loop_period().seconds() + 0.5);
    for (int i = 0; i < n; ++i) step();
  }
  /// Result of the COMMAND_ACK for `cmd` among frames received from index `from`, or -1 if none.
  int ack_since(size_t from, uint16_t cmd) const {
    int result = -1, count = 0;
    for (size_t i = from; i < frames.size(); ++i) {
      if (auto a = mavlink::decode<mavlink::CommandAck>(frames[i]); a && a->command == cmd) {
        result = a->result;
        ++count;
      }
    }
    EXPECT_LE(count, 1) << "at most one COMMAND_ACK per command";
    return result;
  }
  /// Sends (via `send`), runs 0.5 s and returns the ACK result for `cmd` (-1 = no ACK).
  template <class SendFn>
  int exchange(uint16_t cmd, SendFn&& send) {
    const size_t from = frames.size();
    send();
    run(0.5);
    return ack_since(from, cmd);
  }
  Copter& copter() { return g.copter; }

 private:
  mavlink::Parser rx;
};

TEST(LinkSigning, UnsignedCommandIsDroppedWithoutAck) {
  Gcs g(keyed_config());
  SignedGcs s(g, {.require_signing = true});
  ASSERT_TRUE(g.copter.has_signing_key());
  EXPECT_EQ(s.exchange(kDoSetMode, [&] { s.send_unsigned(command_long(kDoSetMode, 1, 4)); }), -1);
  EXPECT_EQ(s.exchange(kArmDisarm, [&] { s.send_unsigned(command_long(kArmDisarm, 1)); }), -1);
  EXPECT_FALSE(g.copter.truth().armed);
  EXPECT_EQ(g.copter.truth().mode_name, "STABILIZE");
  EXPECT_EQ(g.copter.signing_stats(s.ch).unsigned_dropped, 2u);
  EXPECT_EQ(g.copter.signing_stats(s.ch).accepted, 0u);
  // telemetry still flows (unsigned, since no signed frame has arrived), so a GCS can see the vehicle
  ASSERT_FALSE(s.frames.empty());
  for (const auto& f : s.frames) EXPECT_FALSE(f.is_signed);
  // the same commands signed are obeyed: the drops above were the signature check, not the commands
  EXPECT_EQ(s.exchange(kDoSetMode, [&] { s.send_signed(command_long(kDoSetMode, 1, 4)); }), kAccepted);
  EXPECT_EQ(s.exchange(kArmDisarm, [&] { s.send_signed(command_long(kArmDisarm, 1)); }), kAccepted);
  EXPECT_TRUE(g.copter.truth().armed);
}

TEST(LinkSigning, WrongKeyOrTamperedSignatureIsRejected) {
  Gcs g(keyed_config());
  SignedGcs s(g, {.require_signing = true});
  EXPECT_EQ(s.exchange(kDoSetMode, [&] { s.send_signed(command_long(kDoSetMode, 1, 4), key_of(0x12)); }), -1);
  EXPECT_EQ(s.exchange(kArmDisarm, [&] {
    std::array<uint8_t, mavlink::kMaxFrameBytes> buf{};
    const size_t n = mavlink::encode_signed(command_long(kArmDisarm, 1), mavlink::Header{255, 190, 9}, kKey, kLinkId,
                                            sim_timestamp(g.now) + 1000, buf);
    buf[n - 1] ^= 0x40;  // one bit of the signature
    s.send_raw(std::span<const uint8_t>(buf.data(), n));
  }), -1);
  EXPECT_FALSE(g.copter.truth().armed);
  EXPECT_EQ(g.copter.truth().mode_name, "STABILIZE");
  EXPECT_EQ(g.copter.signing_stats(s.ch).bad_signature, 2u);
  for (const auto& f : s.frames) EXPECT_FALSE(f.is_signed) << "no signing before a valid signed frame";
}

TEST(LinkSigning, ValidSignatureIsAcceptedAndRepliesAreSignedWithTheKey) {
  Gcs g(keyed_config());
  SignedGcs s(g, {.require_signing = true});
  s.run(1.0);
  const size_t before = s.frames.size();
  ASSERT_GT(before, 0u);
  EXPECT_EQ(s.exchange(kDoSetMode, [&] { s.send_signed(command_long(kDoSetMode, 1, 4)); }), kAccepted);
  EXPECT_EQ(s.exchange(kArmDisarm, [&] { s.send_signed(command_long(kArmDisarm, 1)); }), kAccepted);
  EXPECT_TRUE(g.copter.truth().armed);
  EXPECT_EQ(g.copter.signing_stats(s.ch).accepted, 2u);
  EXPECT_EQ(g.copter.signing_stats(s.ch).dropped(), 0u);
  s.run(1.0);

  // every frame from the first ACK on is signed with our link id, verifies with the key (an independent verifier
  // with the replay rule: timestamps strictly increase) and is not older than the simulated clock
  mavlink::SignatureVerifier verifier(kKey);
  mavlink::SignatureVerifier wrong(key_of(0x12));
  size_t signed_frames = 0, heartbeats = 0;
  for (size_t i = before; i < s.frames.size(); ++i) {
    const mavlink::Frame& f = s.frames[i];
    ASSERT_TRUE(f.is_signed) << "frame " << i << " msgid " << f.msgid;
    EXPECT_EQ(f.signature[0], kLinkId);
    EXPECT_EQ(verifier.verify(f, sim_timestamp(g.now)), mavlink::VerifyResult::Ok) << "frame " << i << " msgid " << f.msgid;
    EXPECT_EQ(wrong.verify(f, sim_timestamp(g.now)), mavlink::VerifyResult::BadSignature);
    ++signed_frames;
    if (f.msgid == mavlink::Heartbeat::kId) ++heartbeats;
  }
  EXPECT_GT(signed_frames, 50u);  // ~30 telemetry frames per second by default
  EXPECT_GE(heartbeats, 1u);
  // the stream's newest timestamp is at least the simulated clock (10 µs units since 2015)
  EXPECT_GE(verifier.last_timestamp(1, 1, kLinkId), sim_timestamp(g.now) - 1000);
}

TEST(LinkSigning, ReplayedAndTooOldFramesAreRejected) {
  Gcs g(keyed_config());
  SignedGcs s(g, {.require_signing = true});
  EXPECT_EQ(s.exchange(kDoSetMode, [&] { s.send_signed(command_long(kDoSetMode, 1, 4)); }), kAccepted);
  EXPECT_EQ(s.exchange(kArmDisarm, [&] { s.send_signed(command_long(kArmDisarm, 1)); }), kAccepted);
  const std::vector<uint8_t> arm_frame = s.last_sent;
  EXPECT_EQ(s.exchange(kArmDisarm, [&] { s.send_signed(command_long(kArmDisarm, 0)); }), kAccepted);
  EXPECT_FALSE(g.copter.truth().armed);

  // the captured ARM, byte for byte: a valid signature, but its timestamp is not newer than the stream's last
  EXPECT_EQ(s.exchange(kArmDisarm, [&] { s.send_raw(arm_frame); }), -1);
  EXPECT_FALSE(g.copter.truth().armed);
  EXPECT_EQ(g.copter.signing_stats(s.ch).replayed, 1u);

  // the same capture replayed on a second signing link: the replay table is the vehicle's, not the link's
  SignedGcs other(g, {.require_signing = true});
  EXPECT_EQ(other.exchange(kArmDisarm, [&] { other.send_raw(arm_frame); }), -1);
  EXPECT_EQ(g.copter.signing_stats(other.ch).replayed, 1u);
  EXPECT_FALSE(g.copter.truth().armed);

  // a new stream (other link id) signed two minutes behind the vehicle's clock is too old
  const uint64_t old_ts = sim_timestamp(g.now) - 12000000;
  EXPECT_EQ(s.exchange(kArmDisarm, [&] { s.send_signed(command_long(kArmDisarm, 1), kKey, old_ts, 9); }), -1);
  EXPECT_EQ(g.copter.signing_stats(s.ch).too_old, 1u);
  EXPECT_FALSE(g.copter.truth().armed);
  // ... while 30 s behind is within ArduPilot's one-minute window
  const uint64_t recent_ts = sim_timestamp(g.now) - 3000000;
  EXPECT_EQ(s.exchange(kArmDisarm, [&] { s.send_signed(command_long(kArmDisarm, 1), kKey, recent_ts, 10); }), kAccepted);
  EXPECT_TRUE(g.copter.truth().armed);
}

TEST(LinkSigning, RadioStatusIsAcceptedUnsigned) {
  Gcs g(keyed_config());
  SignedGcs s(g, {.require_signing = true});
  mavlink::RadioStatus r;
  r.rssi = 200;
  s.send_unsigned(r);
  s.send_unsigned(command_long(kArmDisarm, 1));
  s.run(0.1);
  EXPECT_EQ(g.copter.signing_stats(s.ch).unsigned_dropped, 1u) << "only the COMMAND_LONG is dropped";
}

TEST(LinkSigning, AgentChannelIsUnaffected) {
  Gcs g(keyed_config());  // g.ch: opened without require_signing, as the engine opens the agent's channel
  SignedGcs s(g, {.require_signing = true});
  g.keep_frames = true;
  EXPECT_EQ(s.exchange(kDoSetMode, [&] { s.send_signed(command_long(kDoSetMode, 1, 4)); }), kAccepted);
  // unsigned commands on the agent channel are obeyed, and the agent's frames stay unsigned
  EXPECT_EQ(g.arm(), kAccepted);
  EXPECT_TRUE(g.copter.truth().armed);
  ASSERT_FALSE(g.frames.empty());
  for (const auto& f : g.frames) EXPECT_FALSE(f.is_signed);
  EXPECT_EQ(g.copter.signing_stats(g.ch).dropped() + g.copter.signing_stats(g.ch).accepted, 0u);
  // a signing channel next to it keeps signing
  s.run(0.5);
  ASSERT_FALSE(s.frames.empty());
  EXPECT_TRUE(s.frames.back().is_signed);
}

TEST(LinkSigning, RepliesFollowAGroundStationClockAheadOfSimulatedTime) {
  // QGroundControl and MAVProxy sign with their wall clock, ahead of the simulated 2026-01-01 epoch; replies stamped
  // with simulated time alone would look a minute too old to them
  Gcs g(keyed_config());
  SignedGcs s(g, {.require_signing = true});
  const uint64_t gcs_ts = sim_timestamp(g.now) + 30ULL * 24 * 3600 * 100000;  // a month ahead
  const size_t from = s.frames.size();
  EXPECT_EQ(s.exchange(kDoSetMode, [&] { s.send_signed(command_long(kDoSetMode, 1, 4), kKey, gcs_ts); }), kAccepted);
  ASSERT_GT(s.frames.size(), from);
  uint64_t prev = 0;
  for (size_t i = from; i < s.frames.size(); ++i) {
    const auto& sig = s.frames[i].signature;
    uint64_t ts = 0;
    for (size_t b = 0; b < 6; ++b) ts |= uint64_t{sig[1 + b]} << (8 * b);
    EXPECT_GE(ts, gcs_ts);
    EXPECT_GT(ts, prev);
    prev = ts;
  }
}

TEST(LinkSigning, NoKeyMeansNoSigning) {
  Gcs g;  // no key: channels cannot require signing, signed frames are handled like any other
  EXPECT_FALSE(g.copter.has_signing_key());
  SignedGcs s(g, {});
  EXPECT_EQ(s.exchange(kDoSetMode, [&] { s.send_signed(command_long(kDoSetMode, 1, 4), key_of(0x55)); }), kAccepted);
  EXPECT_EQ(s.exchange(kArmDisarm, [&] { s.send_unsigned(command_long(kArmDisarm, 1)); }), kAccepted);
  for (const auto& f : s.frames) EXPECT_FALSE(f.is_signed);
}

}  // namespace
}  // namespace skyweave::autopilot
