// The tick pipeline of include/skyweave/engine/simulation.hpp, phase by phase, observed from outside: a probe
// network model logs what the engine hands it and when, and a probe mission logs what its agent sees.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "skyweave/agent/agent.hpp"
#include "skyweave/autopilot/copter.hpp"
#include "skyweave/engine/simulation.hpp"
#include "skyweave/net/network_model.hpp"
#include "skyweave/net/registry.hpp"

namespace skyweave::engine {
namespace {

constexpr Duration kTick = Duration::ms(10);     // loop_rate_hz: 100
constexpr Duration kLatency = Duration::ms(3);   // the probe model's fixed delivery delay

/// What the probe model and mission saw, in call order.
struct Journal {
  std::vector<std::string> model_calls;  // "advance <ns>", "update <id>", "submit <id> <tx ns>"
  std::vector<net::Packet> submitted;
  SimTime sent_at;                       // agent time of vehicle 1's send
  std::vector<SimTime> received_at;      // agent time of each on_packet at vehicle 2
  std::vector<SimTime> rx_times;         // the rx_time the packet carried
  std::optional<SimTime> mode_ack_at;    // agent time the ALT_HOLD command's ack arrived
};

/// Delivers every unicast packet kLatency after its tx time.
class ProbeModel final : public net::NetworkModel {
 public:
  explicit ProbeModel(Journal& j) : j_(j) {}
  std::string name() const override { return "probe"; }
  void add_node(MavId, const net::NodeState&) override {}
  void update_node(MavId id, const net::NodeState&) override { j_.model_calls.push_back("update " + std::to_string(id)); }
  void submit(const net::Packet& p) override {
    j_.model_calls.push_back("submit " + std::to_string(p.id) + " " + std::to_string(p.tx_time.count_ns()));
    j_.submitted.push_back(p);
    pending_.push_back(p);
  }
  void advance_to(SimTime until, std::vector<net::Delivery>& deliveries, std::vector<net::PacketRecord>& records) override {
    j_.model_calls.push_back("advance " + std::to_string(until.count_ns()));
    for (auto it = pending_.begin(); it != pending_.end();) {
      if (it->tx_time + kLatency > until) {
        ++it;
        continue;
      }
      net::Delivery d;
      d.packet_id = it->id;
      d.src = it->src;
      d.dst = it->dst;
      d.payload = it->payload;
      d.tx_time = it->tx_time;
      d.rx_time = it->tx_time + kLatency;
      deliveries.push_back(d);
      net::PacketRecord r;
      r.packet_id = it->id;
      r.src = it->src;
      r.dst = it->dst;
      r.tx_time = it->tx_time;
      r.rx_time = d.rx_time;
      records.push_back(r);
      it = pending_.erase(it);
    }
  }
  void finish(SimTime, std::vector<net::PacketRecord>&) override {}

 private:
  Journal& j_;
  std::vector<net::Packet> pending_;
};

/// Vehicle 1 sends one packet to vehicle 2 at start and asks its flight controller for ALT_HOLD.
class ProbeMission final : public agent::Agent {
 public:
  explicit ProbeMission(Journal& j) : j_(j) {}
  void on_start(agent::AgentContext& ctx) override {
    if (ctx.id() != 1) return;
    j_.sent_at = ctx.now();
    (void)ctx.ncu().send(2, std::string_view("ping"));
    ctx.mcu().set_mode(agent::CopterMode::AltHold, [&](agent::CommandResult) { j_.mode_ack_at = ctx.now(); });
  }
  void on_packet(agent::AgentContext& ctx, const agent::ReceivedPacket& p) override {
    j_.received_at.push_back(ctx.now());
    j_.rx_times.push_back(p.rx_time);
  }

 private:
  Journal& j_;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream is(text);
  for (std::string l; std::getline(is, l);) out.push_back(l);
  return out;
}

SimTime tick_time(int k) { return SimTime() + kTick * k; }

class SimulationPhases : public ::testing::Test {
 protected:
  void SetUp() override {
    networks_.add("probe", [this](const net::ModelContext&) { return std::make_unique<ProbeModel>(journal_); });
    missions_.add("probe", "test probe", [this](const agent::MissionSetup&) { return std::make_unique<ProbeMission>(journal_); });
    out_dir_ = ::testing::TempDir() + "/sw-phases-" + std::to_string(getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::remove_all(out_dir_);
  }

  /// A 100 Hz run of two probe vehicles lasting `duration_s`.
  std::unique_ptr<Simulation> start(double duration_s = 1.0) {
    const auto sc = parse_scenario("name: phases\nduration_s: " + std::to_string(duration_s) +
                                       "\nloop_rate_hz: 100\ntelemetry_rate_hz: 10\nnetwork: {model: probe}\n"
                                       "vehicles:\n  - count: 2\n    mission: probe\n",
                                   "phases.yaml");
    RunOptions o;
    o.out_dir = out_dir_;
    o.write_tlogs = false;
    return std::make_unique<Simulation>(sc, missions_, networks_, o);
  }

  Journal journal_;
  agent::MissionRegistry missions_;
  net::NetworkRegistry networks_;
  std::string out_dir_;
};

TEST_F(SimulationPhases, EveryTickAdvancesTheModelThenPushesPositionsInIdOrderThenSubmits) {
  auto sim = start();
  for (int k = 1; k <= 3; ++k) ASSERT_TRUE(sim->step());
  const std::string first_tick_ns = std::to_string(tick_time(1).count_ns());
  const std::string tx_ns = std::to_string((tick_time(0) + kTick).count_ns());
  const std::vector<std::string> expected = {
      "advance " + first_tick_ns, "update 1", "update 2", "submit 1 " + tx_ns,  // tick 1: the send of on_start
      "advance " + std::to_string(tick_time(2).count_ns()), "update 1", "update 2",
      "advance " + std::to_string(tick_time(3).count_ns()), "update 1", "update 2"};
  EXPECT_EQ(journal_.model_calls, expected);
}

TEST_F(SimulationPhases, APacketSentInTickKIsSubmittedThenAndDeliveredAtItsReceiveTime) {
  auto sim = start();
  ASSERT_TRUE(sim->step());
  ASSERT_EQ(journal_.submitted.size(), 1u);
  EXPECT_EQ(journal_.sent_at, tick_time(0));  // on_start runs in tick 1's agent phase, at the start time
  // the NCU-to-radio latency: the model sees the send one loop period after the agent's call
  EXPECT_EQ(journal_.submitted[0].tx_time, journal_.sent_at + kTick);
  EXPECT_TRUE(journal_.received_at.empty());
  ASSERT_TRUE(sim->step());  // tick 2's deliver phase: rx = 10 + 3 ms <= 20 ms, run as an event at rx
  ASSERT_EQ(journal_.received_at.size(), 1u);
  EXPECT_EQ(journal_.rx_times[0], tick_time(1) + kLatency);
  EXPECT_EQ(journal_.received_at[0], journal_.rx_times[0]);  // the agent's clock reads the receive time
  EXPECT_EQ(sim->progress().packets_sent, 1u);
  EXPECT_EQ(sim->progress().packets_delivered, 1u);
}

TEST_F(SimulationPhases, ACommandReachesTheAutopilotInTheSameTickAndItsAckTheAgentInTheNext) {
  auto sim = start();
  ASSERT_TRUE(sim->step());
  // phase 3 follows phase 2: the command the agent wrote in tick 1 has been executed in tick 1
  EXPECT_EQ(sim->copter(1).truth().mode_name, "ALT_HOLD");
  EXPECT_EQ(sim->copter(2).truth().mode_name, "STABILIZE");
  EXPECT_FALSE(journal_.mode_ack_at.has_value());  // the ack is in the autopilot's outbox until tick 2
  ASSERT_TRUE(sim->step());
  ASSERT_TRUE(journal_.mode_ack_at.has_value());
  EXPECT_EQ(*journal_.mode_ack_at, tick_time(2));
}

TEST_F(SimulationPhases, FlightEventsAreRecordedAtTheTickTheyHappenAndTelemetryAtItsPeriod) {
  auto sim = start(1.0);
  int ticks = 0;
  while (sim->step()) {
    ++ticks;
    EXPECT_TRUE(sim->copter(1).events().empty()) << "phase 5 drains the flight controller's events every tick";
  }
  EXPECT_EQ(ticks, 100);
  sim->finish(0.0);
  const auto events = lines_of(slurp(out_dir_ + "/events.csv"));
  ASSERT_GE(events.size(), 2u);
  EXPECT_EQ(events[1], "0.0100,1,MODE,ALT_HOLD");  // tick 1, the tick the command was executed
  const auto telemetry = lines_of(slurp(out_dir_ + "/telemetry.csv"));
  ASSERT_EQ(telemetry.size(), 1u + 10 * 2) << "one row per vehicle every 0.1 s of the 1 s run";
  for (int k = 1; k <= 10; ++k) {
    char t[16];
    std::snprintf(t, sizeof t, "%.3f,", 0.1 * k);
    EXPECT_EQ(telemetry[static_cast<size_t>(2 * k - 1)].rfind(std::string(t) + "1,", 0), 0u) << telemetry[2 * k - 1];
    EXPECT_EQ(telemetry[static_cast<size_t>(2 * k)].rfind(std::string(t) + "2,", 0), 0u) << telemetry[2 * k];
  }
}

/// Records, at each exchange, the time and what vehicle 1's flight controller shows.
class ProbeLink final : public LiveLink {
 public:
  explicit ProbeLink(Simulation& sim) : sim_(sim) {}
  void exchange(SimTime now) override {
    times.push_back(now);
    modes.push_back(sim_.copter(1).truth().mode_name);
  }
  std::vector<SimTime> times;
  std::vector<std::string> modes;

 private:
  Simulation& sim_;
};

TEST_F(SimulationPhases, LiveLinksExchangeAfterTheAgentsAndBeforeTheAutopilot) {
  auto sim = start();
  ProbeLink link(*sim);
  sim->add_live_link(&link);
  ASSERT_TRUE(sim->step());
  ASSERT_TRUE(sim->step());
  EXPECT_EQ(link.times, (std::vector<SimTime>{tick_time(1), tick_time(2)}));
  // in tick 1 the agent's ALT_HOLD command is written but not yet executed by the autopilot phase
  EXPECT_EQ(link.modes, (std::vector<std::string>{"STABILIZE", "ALT_HOLD"}));
}

TEST_F(SimulationPhases, CheckingAScenarioLeavesItRunnable) {
  // the scenario is read, never marked: validating first and then running sees the same unknown key
  const auto bad = parse_scenario("name: p\nnetwork: {model: range, rnage_m: 5}\nvehicles:\n  - count: 1\n", "p.yaml");
  net::NetworkRegistry builtin;
  net::register_builtin_network_models(builtin);
  for (int pass = 0; pass < 2; ++pass) {
    try {
      check_scenario(bad, missions_, builtin);
      ADD_FAILURE() << "pass " << pass << ": the misspelt key passed";
    } catch (const ConfigError& e) {
      EXPECT_STREQ(e.what(), "p.yaml:2: field 'rnage_m' (network): unknown field (did you mean range_m?)");
    }
  }
}

}  // namespace
}  // namespace skyweave::engine
