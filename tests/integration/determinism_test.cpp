// Determinism: the same scenario and seed give a byte-identical packets.csv with the built-in wifi
// model and with the ns-3 backend; another seed gives a different one. The run is a short node-to-node at
// 11 Mb/s on its cliff (45 and 50 m), where losses, retries and backoff make every random stream count.
#include <gtest/gtest.h>

#include <string>

#include "run_helpers.hpp"

namespace skyweave::testing {
namespace {

std::string packets_csv(const std::string& model, const std::string& seed, const std::string& run_name) {
  const std::string dir = run_scenario("scenarios/node-to-node.yaml", run_name,
                                       {{"seed", seed},
                                        {"network.model", model},
                                        {"network.rate", "11"},
                                        {"vehicles.1.east_m", "45"},
                                        {"vehicles.1.params.stops", "2"},
                                        {"vehicles.1.params.packets_per_stop", "200"},
                                        {"vehicles.1.params.rate_hz", "20"}});
  return read_file(dir + "/packets.csv");
}

void expect_deterministic(const std::string& model) {
  const std::string a = packets_csv(model, "1", model + "-seed1-a");
  const std::string b = packets_csv(model, "1", model + "-seed1-b");
  const std::string c = packets_csv(model, "2", model + "-seed2");
  ASSERT_GT(a.size(), 10000u);  // ~400 probes and the handshakes
  EXPECT_TRUE(a == b) << model << ": same seed, different packets.csv";
  EXPECT_FALSE(a == c) << model << ": another seed gave the same packets.csv";
}

TEST(Determinism, WifiPacketsCsvIsByteIdenticalForTheSameSeed) { expect_deterministic("wifi"); }

#ifdef SKYWEAVE_HAVE_NS3
TEST(Determinism, Ns3PacketsCsvIsByteIdenticalForTheSameSeed) { expect_deterministic("ns3"); }

// 802.15.4 on its edge (117 and 124 m: 69 % and 11 % delivered), where CSMA/CA backoffs and the error model draw
TEST(Determinism, LrWpanPacketsCsvIsByteIdenticalForTheSameSeed) {
  auto run = [](const std::string& seed, const std::string& name) {
    const std::string dir = run_scenario("scenarios/node-to-node-802154.yaml", name,
                                         {{"seed", seed},
                                          {"vehicles.1.east_m", "117"},
                                          {"vehicles.1.params.stops", "2"},
                                          {"vehicles.1.params.packets_per_stop", "200"},
                                          {"vehicles.1.params.rate_hz", "20"}});
    return read_file(dir + "/packets.csv");
  };
  const std::string a = run("1", "lrwpan-seed1-a");
  const std::string b = run("1", "lrwpan-seed1-b");
  const std::string c = run("2", "lrwpan-seed2");
  ASSERT_GT(a.size(), 10000u);
  EXPECT_TRUE(a == b) << "same seed, different packets.csv";
  EXPECT_FALSE(a == c) << "another seed gave the same packets.csv";
  EXPECT_NE(a.find("retry_limit"), std::string::npos);  // losses on the edge are attributed
}
#endif

}  // namespace
}  // namespace skyweave::testing
