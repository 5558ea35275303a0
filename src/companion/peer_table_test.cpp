// The peer table: --peer parsing and its errors, learning from hellos, static entries kept.
#include "skyweave/companion/peer_table.hpp"

#include <gtest/gtest.h>

#include "skyweave/core/settings.hpp"

namespace skyweave::companion {
namespace {

std::string error_of(const std::string& text) {
  try {
    (void)parse_peer(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ParsePeer, ReadsIdAddressAndPort) {
  const auto [id, a] = parse_peer("2=10.77.0.2:14600");
  EXPECT_EQ(id, 2);
  EXPECT_EQ(a.address, "10.77.0.2");
  EXPECT_EQ(a.port, 14600);
  EXPECT_EQ(a.text(), "10.77.0.2:14600");
}

TEST(ParsePeer, NamesTheOptionAndTheProblem) {
  const std::string tail = "; expected ID=ADDR:PORT, e.g. 2=10.0.0.2:14600";
  EXPECT_EQ(error_of("10.0.0.2:14600"), "--peer '10.0.0.2:14600': no '='" + tail);
  EXPECT_EQ(error_of("0=10.0.0.2:14600"), "--peer '0=10.0.0.2:14600': MAV id '0' is not a number in 1..65534" + tail);
  EXPECT_EQ(error_of("65535=10.0.0.2:1"), "--peer '65535=10.0.0.2:1': MAV id '65535' is not a number in 1..65534" + tail);
  EXPECT_EQ(error_of("2=10.0.0.2"), "--peer '2=10.0.0.2': no port" + tail);
  EXPECT_EQ(error_of("2=drone2:14600"), "--peer '2=drone2:14600': 'drone2' is not an IPv4 address" + tail);
  EXPECT_EQ(error_of("2=10.0.0.2:0"), "--peer '2=10.0.0.2:0': port '0' is not a number in 1..65535" + tail);
}

TEST(PeerTable, LearnsNewPeersAndMovesThemButKeepsStaticOnes) {
  PeerTable t;
  t.add_static(3, {"10.0.0.3", 14600});
  EXPECT_EQ(t.learn(2, {"10.0.0.2", 14600}), PeerTable::Learned::New);
  EXPECT_EQ(t.learn(2, {"10.0.0.2", 14600}), PeerTable::Learned::Nothing);
  EXPECT_EQ(t.learn(2, {"10.0.0.22", 14600}), PeerTable::Learned::Moved);
  EXPECT_EQ(t.find(2)->address, "10.0.0.22");
  EXPECT_EQ(t.learn(3, {"10.0.0.99", 14600}), PeerTable::Learned::Nothing);  // the operator's word stands
  EXPECT_EQ(t.find(3)->address, "10.0.0.3");
  EXPECT_TRUE(t.entries().at(3).is_static);
  EXPECT_FALSE(t.entries().at(2).is_static);
  EXPECT_FALSE(t.find(4).has_value());
}

}  // namespace
}  // namespace skyweave::companion
