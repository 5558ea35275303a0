// ARP in the ns-3 backend. `arp: static` (what `auto` means without routing) fills every ARP cache with all
// MAVs' addresses, like the built-in model (which has no ARP). With `arp: dynamic` (ns-3's own ARP, what `auto`
// means with a routing protocol) a resolution that goes unanswered
// three times marks the neighbour dead, and every packet to it is dropped for ArpCache::DeadTimeout (100 s)
// even after the link is good again: this stopped node-to-node runs whose END message came back too soon.
#include <gtest/gtest.h>

#include "ns3_test_support.hpp"

namespace skyweave::net_ns3 {
namespace {

using testing::at;
using testing::Harness;
using testing::packet_of;

// 1 Hz unicasts 1 -> 2 for 20 s, out of range (2 km) for the first `far_s` seconds and 10 m apart after
size_t delivered(const std::string& arp, int far_s) {
  Harness h({{"arp", arp}});
  h.model->add_node(1, at(0, 0));
  h.model->add_node(2, at(0, far_s > 0 ? 2000 : 10));
  uint64_t id = 1;
  for (int s = 0; s < 20; ++s) {
    const SimTime t = SimTime() + Duration::s(s);
    h.advance(t);
    if (s == far_s) h.model->update_node(2, at(0, 10));
    h.submit(packet_of(id++, 1, 2, t, 20));
  }
  h.advance(SimTime() + Duration::s(25));
  for (const auto& d : h.deliveries) EXPECT_GT(d.packet_id, static_cast<uint64_t>(far_s));  // none from 2 km
  return h.deliveries.size();
}

TEST(Ns3Arp, StaticCachesDeliverAsSoonAsTheLinkIsBack) {
  EXPECT_EQ(delivered("static", 0), 20u);
  EXPECT_EQ(delivered("static", 10), 10u);
}

TEST(Ns3Arp, DynamicArpBlackholesADeadNeighbourFor100s) {
  EXPECT_EQ(delivered("dynamic", 0), 20u);  // ARP itself works on a good link
  EXPECT_EQ(delivered("dynamic", 10), 0u);  // but the dead entry outlives the outage
}

}  // namespace
}  // namespace skyweave::net_ns3
