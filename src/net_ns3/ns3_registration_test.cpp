#include <gtest/gtest.h>

#include <algorithm>

#include "ns3_test_support.hpp"
#include "skyweave/net/registry.hpp"

namespace skyweave::net_ns3 {
namespace {

TEST(Ns3Registration, RegistryBuildsTheNs3Model) {
  net::NetworkRegistry registry;
  register_ns3_network_model(registry);
  const auto names = registry.names();
  EXPECT_NE(std::find(names.begin(), names.end(), "ns3"), names.end());

  const RngStreams streams(3);
  const Settings settings = testing::settings_of({{"model", "ns3"}, {"rate", "11"}});
  auto model = registry.create("ns3", net::ModelContext{settings, streams});
  ASSERT_TRUE(model);
  EXPECT_EQ(model->name(), "ns3");
  model->add_node(1, testing::at(0, 0));
  model->add_node(2, testing::at(10, 0));
  std::vector<net::Delivery> deliveries;
  std::vector<net::PacketRecord> records;
  model->advance_to(SimTime::from_seconds(0.01), deliveries, records);
  model->submit(testing::packet_of(1, 2, 1, SimTime::from_seconds(0.01), 12));
  model->advance_to(SimTime::from_seconds(0.05), deliveries, records);
  EXPECT_EQ(deliveries.size(), 1u);
}

TEST(Ns3Registration, MisspeltKeyIsAConfigError) {
  net::NetworkRegistry registry;
  register_ns3_network_model(registry);
  const RngStreams streams(3);
  const Settings settings = testing::settings_of({{"model", "ns3"}, {"routng", "olsr"}});
  EXPECT_THROW(registry.create("ns3", net::ModelContext{settings, streams}), ConfigError);
}

}  // namespace
}  // namespace skyweave::net_ns3
