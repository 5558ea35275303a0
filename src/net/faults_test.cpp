#include "skyweave/net/faults.hpp"

#include <gtest/gtest.h>

#include "net_test_support.hpp"
#include "skyweave/net/range_model.hpp"
#include "skyweave/net/registry.hpp"

namespace skyweave::net {
namespace {

using testing::Harness;
using testing::ms;

Settings network_settings(const std::vector<std::pair<std::string, std::string>>& kv) {
  Settings s("network");
  int line = 2;
  for (const auto& [k, v] : kv) s.set(k, v, "f.yaml:" + std::to_string(line++));
  return s;
}

std::string error_of(const Settings& s, const std::set<MavId>* ids = nullptr) {
  try {
    (void)fault_schedule_from_settings(s, ids);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// three MAVs 10 m apart on a 100 m range network, with the given faults
Harness faulty_range(FaultSchedule faults) {
  RngStreams streams(1);
  Harness h(with_faults(std::make_unique<RangeModel>(RangeConfig{}, streams), std::move(faults)));
  for (MavId id = 1; id <= 3; ++id) h.add(id, Vec3(10.0 * id, 0, 0));
  return h;
}

FaultWindow window(int from_ms, int to_ms, std::vector<std::vector<MavId>> groups = {}) {
  FaultWindow w;
  w.from = ms(from_ms);
  w.to = ms(to_ms);
  w.kind = groups.empty() ? FaultWindow::Kind::TotalLoss : FaultWindow::Kind::Partition;
  w.groups = std::move(groups);
  return w;
}

const PacketRecord& record_of(const Harness& h, uint64_t id, MavId dst) {
  for (const auto& r : h.records)
    if (r.packet_id == id && r.dst == dst) return r;
  ADD_FAILURE() << "no record for packet " << id << " to " << dst;
  static const PacketRecord none;
  return none;
}

TEST(NetworkFaults, TotalLossOnlyInsideItsWindow) {
  Harness h = faulty_range(FaultSchedule{{window(100, 200)}});
  const uint64_t before = h.send(ms(99), 1, 2, 10);
  const uint64_t first = h.send(ms(100), 1, kBroadcastId, 10);
  const uint64_t last = h.send(ms(199), 2, 3, 10);
  const uint64_t after = h.send(ms(200), 1, 2, 10);
  h.finish(ms(1000));
  EXPECT_TRUE(record_of(h, before, 2).delivered());
  EXPECT_TRUE(record_of(h, after, 2).delivered());
  for (const MavId dst : {2, 3}) {
    const PacketRecord& r = record_of(h, first, dst);
    EXPECT_FALSE(r.delivered());
    EXPECT_EQ(r.loss, LossReason::TotalLoss);
    EXPECT_NEAR(r.distance_m, 10.0 * (dst - 1), 1e-9);
  }
  EXPECT_EQ(record_of(h, last, 3).loss, LossReason::TotalLoss);
  EXPECT_EQ(h.deliveries.size(), 2u);
  EXPECT_EQ(h.records.size(), 5u);  // one per intended receiver, lost or not
  // packets lost to a total-loss window never reached the model: nothing was put on the air for them
  EXPECT_EQ(h.model().counters(1)->data_tx_packets, 2u);
}

TEST(NetworkFaults, PartitionCutsOnlyBetweenGroupsAndUnlistedMavsFormAGroup) {
  Harness h = faulty_range(FaultSchedule{{window(0, 1000, {{1}})}});  // MAV 1 alone; 2 and 3 together
  const uint64_t bcast = h.send(ms(10), 2, kBroadcastId, 10);
  const uint64_t cut = h.send(ms(20), 1, 3, 10);
  const uint64_t inside = h.send(ms(30), 3, 2, 10);
  h.finish(ms(2000));
  EXPECT_EQ(record_of(h, bcast, 1).loss, LossReason::Partition);
  EXPECT_FALSE(record_of(h, bcast, 1).delivered());
  EXPECT_TRUE(record_of(h, bcast, 3).delivered());
  EXPECT_EQ(record_of(h, cut, 3).loss, LossReason::Partition);
  EXPECT_TRUE(record_of(h, inside, 2).delivered());
  EXPECT_EQ(h.delivered(2, 1), 0u);
  EXPECT_EQ(h.delivered(2, 3), 1u);
  EXPECT_EQ(h.delivered(3, 2), 1u);
  EXPECT_EQ(h.deliveries.size(), 2u);
}

TEST(NetworkFaults, SendTimeDecidesSoPacketsOnTheAirBeforeTheWindowArrive) {
  RngStreams streams(1);
  RangeConfig slow;
  slow.latency = Duration::ms(50);
  Harness h(with_faults(std::make_unique<RangeModel>(slow, streams), FaultSchedule{{window(100, 200)}}));
  h.add(1, Vec3::Zero());
  h.add(2, Vec3(5, 0, 0));
  const uint64_t early = h.send(ms(90), 1, 2, 10);  // arrives at 140 ms, inside the window
  h.finish(ms(1000));
  EXPECT_TRUE(record_of(h, early, 2).delivered());
}

TEST(NetworkFaults, EmptyScheduleIsTheModelItself) {
  RngStreams streams(1);
  auto inner = std::make_unique<RangeModel>(RangeConfig{}, streams);
  NetworkModel* raw = inner.get();
  EXPECT_EQ(with_faults(std::move(inner), FaultSchedule{}).get(), raw);
}

TEST(NetworkFaults, ReadFromSettings) {
  const auto s = network_settings({{"model", "range"},
                                   {"faults.0.from_s", "30"},
                                   {"faults.0.to_s", "40.5"},
                                   {"faults.0.loss", "total"},
                                   {"faults.1.from_s", "50"},
                                   {"faults.1.to_s", "60"},
                                   {"faults.1.partition.0.0", "1"},
                                   {"faults.1.partition.0.1", "2"},
                                   {"faults.1.partition.1.0", "3"}});
  const FaultSchedule f = fault_schedule_from_settings(s);
  ASSERT_EQ(f.windows.size(), 2u);
  EXPECT_EQ(f.windows[0].kind, FaultWindow::Kind::TotalLoss);
  EXPECT_EQ(f.windows[0].from, SimTime() + Duration::s(30));
  EXPECT_EQ(f.windows[0].to, SimTime() + Duration::ms(40500));
  EXPECT_EQ(f.windows[1].groups, (std::vector<std::vector<MavId>>{{1, 2}, {3}}));
  EXPECT_EQ(f.cut(1, 3, SimTime() + Duration::s(55)), LossReason::Partition);
  EXPECT_EQ(f.cut(1, 2, SimTime() + Duration::s(55)), LossReason::None);
  EXPECT_EQ(f.cut(1, 2, SimTime() + Duration::s(35)), LossReason::TotalLoss);
  EXPECT_TRUE(fault_schedule_from_settings(network_settings({{"model", "range"}})).empty());
  EXPECT_TRUE(fault_schedule_from_settings(network_settings({{"faults", ""}})).empty());  // `faults:` alone
}

TEST(NetworkFaults, BadSettingsNameFileLineAndField) {
  using KV = std::vector<std::pair<std::string, std::string>>;
  const std::set<MavId> ids{1, 2, 3};
  const auto err = [&](const KV& kv) { return error_of(network_settings(kv), &ids); };
  EXPECT_EQ(err({{"faults.0.from_s", "10"}, {"faults.0.to_s", "5"}, {"faults.0.loss", "total"}}),
            "f.yaml:3: field 'faults.0.to_s' (network): must be later than from_s (10)");
  EXPECT_EQ(err({{"faults.0.from_s", "-1"}, {"faults.0.to_s", "5"}, {"faults.0.loss", "total"}}),
            "f.yaml:2: field 'faults.0.from_s' (network): value -1 is outside [0, 3.1536e+07]");
  EXPECT_EQ(err({{"faults.0.from_s", "1"}, {"faults.0.to_s", "5"}}),
            "f.yaml:2: field 'faults.0.from_s' (network): missing 'loss: total' or 'partition'");
  EXPECT_EQ(err({{"faults.0.from_s", "1"}, {"faults.0.loss", "total"}}),
            "f.yaml:2: field 'faults.0.from_s' (network): missing 'to_s'");
  EXPECT_EQ(err({{"faults.0.from_s", "1"}, {"faults.0.to_s", "2"}, {"faults.0.loss", "some"}}),
            "f.yaml:4: field 'faults.0.loss' (network): 'some' is not one of: total");
  EXPECT_EQ(err({{"faults.0.from_s", "1"}, {"faults.0.to_s", "2"}, {"faults.0.loss", "total"}, {"faults.0.partition.0.0", "1"}}),
            "f.yaml:2: field 'faults.0.from_s' (network): give either 'loss' or 'partition', not both");
  EXPECT_EQ(err({{"faults.0.from_s", "1"}, {"faults.0.to_s", "2"}, {"faults.0.partition.0.0", "1"}, {"faults.0.partition.1.0", "1"}}),
            "f.yaml:5: field 'faults.0.partition.1.0' (network): MAV 1 is in two groups");
  EXPECT_EQ(err({{"faults.0.from_s", "1"}, {"faults.0.to_s", "2"}, {"faults.0.partition.0.0", "7"}}),
            "f.yaml:4: field 'faults.0.partition.0.0' (network): MAV 7 is not in the scenario");
  EXPECT_EQ(err({{"faults.0.from_s", "1"}, {"faults.0.to_s", "2"}, {"faults.0.partition.0", "1"}}),
            "f.yaml:4: field 'faults.0.partition.0' (network): expected a group: a list of MAV ids such as [1, 2]");
  EXPECT_EQ(err({{"faults.0.from_s", "1"}, {"faults.0.to_s", "2"}, {"faults.0.loss", "total"}, {"faults.0.too_s", "3"}}),
            "f.yaml:5: field 'faults.0.too_s' (network): unknown field (did you mean faults.0.to_s, faults.0.from_s or "
            "faults.0.loss?)");
  EXPECT_EQ(err({{"faults", "all"}}),
            "f.yaml:2: field 'faults' (network): expected a list of fault windows, e.g. [{from_s: 30, to_s: 40, loss: total}]");
  EXPECT_EQ(err({{"faults.0", "x"}}),
            "f.yaml:2: field 'faults.0' (network): expected a mapping {from_s, to_s, loss: total} or {from_s, to_s, "
            "partition: [[...], ...]}");
}

TEST(NetworkFaults, RegistryAppliesThemToAnyModelAndHidesTheKeysFromIt) {
  NetworkRegistry reg;
  register_builtin_network_models(reg);
  RngStreams streams(1);
  for (const std::string name : {"range", "wifi"}) {
    const auto s = network_settings({{"model", name}, {"faults.0.from_s", "0"}, {"faults.0.to_s", "1"}, {"faults.0.loss", "total"}});
    Harness h(reg.create(name, ModelContext{s, streams}));
    EXPECT_EQ(h.model().name(), name);
    h.add(1, Vec3::Zero());
    h.add(2, Vec3(5, 0, 0));
    h.send(ms(500), 1, 2, 10);
    h.send(ms(1500), 1, 2, 10);
    h.finish(ms(3000));
    ASSERT_EQ(h.records.size(), 2u) << name;
    EXPECT_EQ(h.records[0].loss, LossReason::TotalLoss) << name;
    EXPECT_TRUE(h.records[1].delivered()) << name;
  }
  const auto bad = network_settings({{"model", "range"}, {"faults.0.from_s", "0"}});
  EXPECT_THROW((void)reg.create("range", ModelContext{bad, streams}), ConfigError);
}

}  // namespace
}  // namespace skyweave::net
