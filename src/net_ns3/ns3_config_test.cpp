#include "ns3_config.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace skyweave::net_ns3 {
namespace {

Settings make(const std::vector<std::pair<std::string, std::string>>& kv) {
  Settings s("network");
  int line = 10;
  for (const auto& [k, v] : kv) s.set(k, v, "scenario.yaml:" + std::to_string(line++));
  return s;
}

std::string error_of(const Settings& s) {
  try {
    parse_ns3_config(s);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::map<std::string, std::string> defaults_of(const Ns3Config& c) {
  std::map<std::string, std::string> m;
  for (const auto& a : c.defaults) m[a.name] = a.value;
  return m;
}

TEST(Ns3Config, DefaultsLeaveNs3Alone) {
  const Ns3Config c = parse_ns3_config(make({{"model", "ns3"}}));
  EXPECT_EQ(c.wifi_mode, "DsssRate1Mbps");
  EXPECT_TRUE(c.preamble_detection);
  EXPECT_EQ(c.propagation, Ns3Propagation::LogDistance);
  EXPECT_EQ(c.routing, Ns3Routing::None);
  EXPECT_TRUE(c.static_arp);
  EXPECT_FALSE(c.pcap);
  EXPECT_DOUBLE_EQ(c.loss_timeout_s, 30.0);
  EXPECT_DOUBLE_EQ(c.tx_jitter_s, 0.0);
  EXPECT_TRUE(c.defaults.empty());  // no attribute default touched
}

TEST(Ns3Config, ReadsModelKeys) {
  const Ns3Config c = parse_ns3_config(make({{"rate", "5.5"},
                                             {"preamble_detection", "false"},
                                             {"routing", "aodv"},
                                             {"arp", "dynamic"},
                                             {"pcap", "true"},
                                             {"loss_timeout_s", "5"},
                                             {"tx_jitter_s", "0.002"}}));
  EXPECT_EQ(c.wifi_mode, "DsssRate5_5Mbps");
  EXPECT_FALSE(c.preamble_detection);
  EXPECT_EQ(c.routing, Ns3Routing::Aodv);
  EXPECT_FALSE(c.static_arp);
  EXPECT_FALSE(parse_ns3_config(make({{"routing", "olsr"}})).static_arp);  // auto: dynamic with routing
  EXPECT_TRUE(parse_ns3_config(make({{"routing", "olsr"}, {"arp", "static"}})).static_arp);
  EXPECT_TRUE(c.pcap);
  EXPECT_EQ(c.pcap_dir, "");  // the run folder is the engine's, set by make_ns3_network_model's caller
  EXPECT_DOUBLE_EQ(c.loss_timeout_s, 5.0);
  EXPECT_DOUBLE_EQ(c.tx_jitter_s, 0.002);
}

TEST(Ns3Config, TypedKeysBecomeAttributeDefaults) {
  const Ns3Config c = parse_ns3_config(make({{"tx_power_dbm", "20"},
                                             {"rx_gain_db", "-10"},
                                             {"noise_figure_db", "5"},
                                             {"preamble_min_rssi_dbm", "-101"},
                                             {"exponent", "2.5"},
                                             {"reference_loss_db", "40.095"},
                                             {"queue_limit_packets", "64"},
                                             {"queue_max_delay_ms", "250"},
                                             {"retry_limit", "4"},
                                             {"attributes.ns3::WifiPhy::TxGain", "1.5"}}));
  const auto d = defaults_of(c);
  EXPECT_EQ(d.at("ns3::WifiPhy::TxPowerStart"), "20");
  EXPECT_EQ(d.at("ns3::WifiPhy::TxPowerEnd"), "20");
  EXPECT_EQ(d.at("ns3::WifiPhy::RxGain"), "-10");
  EXPECT_EQ(d.at("ns3::WifiPhy::RxNoiseFigure"), "5");
  EXPECT_EQ(d.at("ns3::ThresholdPreambleDetectionModel::MinimumRssi"), "-101");
  EXPECT_EQ(d.at("ns3::LogDistancePropagationLossModel::Exponent"), "2.5");
  EXPECT_EQ(std::stod(d.at("ns3::LogDistancePropagationLossModel::ReferenceLoss")), 40.095);
  EXPECT_EQ(d.at("ns3::WifiMacQueue::MaxSize"), "64p");
  EXPECT_EQ(d.at("ns3::WifiMacQueue::MaxDelay"), "250ms");
  EXPECT_EQ(d.at("ns3::WifiRemoteStationManager::MaxSsrc"), "4");
  EXPECT_EQ(d.at("ns3::WifiPhy::TxGain"), "1.5");
  ASSERT_FALSE(c.defaults.empty());
  EXPECT_EQ(c.defaults.back().key, "attributes.ns3::WifiPhy::TxGain");  // user attributes after typed keys
  EXPECT_FALSE(c.defaults.back().generated);
  EXPECT_TRUE(c.defaults.front().generated);
}

TEST(Ns3Config, PropagationChoice) {
  const Ns3Config friis = parse_ns3_config(make({{"propagation", "friis"}, {"frequency_hz", "2.412e9"}}));
  EXPECT_EQ(friis.propagation, Ns3Propagation::Friis);
  EXPECT_EQ(std::stod(defaults_of(friis).at("ns3::FriisPropagationLossModel::Frequency")), 2.412e9);
  const Ns3Config fixed = parse_ns3_config(make({{"fixed_rss_dbm", "-90"}}));
  EXPECT_EQ(fixed.propagation, Ns3Propagation::Fixed);  // as in the built-in model, fixed_rss_dbm alone is enough
  EXPECT_EQ(defaults_of(fixed).at("ns3::FixedRssLossModel::Rss"), "-90");
  EXPECT_EQ(parse_ns3_config(make({{"propagation", "fixed"}, {"fixed_rss_dbm", "-90"}})).propagation,
            Ns3Propagation::Fixed);
}

TEST(Ns3Config, RateNamesAreDsss) {
  EXPECT_EQ(parse_ns3_config(make({{"rate", "2"}})).wifi_mode, "DsssRate2Mbps");
  EXPECT_EQ(parse_ns3_config(make({{"rate", "11"}})).wifi_mode, "DsssRate11Mbps");
  EXPECT_EQ(parse_ns3_config(make({{"rate", "11.0"}})).wifi_mode, "DsssRate11Mbps");
  EXPECT_EQ(parse_ns3_config(make({{"rate", "DsssRate5_5Mbps"}})).wifi_mode, "DsssRate5_5Mbps");
}

TEST(Ns3Config, BadValuesNameTheKeyAndLocation) {
  const std::string rate = error_of(make({{"rate", "6"}}));
  EXPECT_NE(rate.find("scenario.yaml:10"), std::string::npos) << rate;
  EXPECT_NE(rate.find("'rate'"), std::string::npos) << rate;
  EXPECT_NE(error_of(make({{"rate", "OfdmRate6Mbps"}})).find("'rate'"), std::string::npos);
  EXPECT_NE(error_of(make({{"routing", "batman"}})).find("'routing'"), std::string::npos);
  EXPECT_NE(error_of(make({{"propagation", "fixed"}})).find("fixed_rss_dbm"), std::string::npos);
  EXPECT_NE(error_of(make({{"tx_power_dbm", "loud"}})).find("'tx_power_dbm'"), std::string::npos);
  EXPECT_NE(error_of(make({{"retry_limit", "0"}})).find("'retry_limit'"), std::string::npos);
  EXPECT_NE(error_of(make({{"attributes.WifiPhy::RxGain", "1"}})).find("attributes.WifiPhy::RxGain"),
            std::string::npos);
  EXPECT_NE(error_of(make({{"noise_bandwidth_mhz", "22"}})).find("20 MHz"), std::string::npos);
  EXPECT_EQ(error_of(make({{"noise_bandwidth_mhz", "20"}})), "");
  EXPECT_NE(error_of(make({{"header_bytes", "0"}})).find("22-byte wire header"), std::string::npos);
  EXPECT_EQ(error_of(make({{"header_bytes", "22"}})), "");
  EXPECT_NE(error_of(make({{"cw_min", "15"}})).find("'cw_min'"), std::string::npos);
}

TEST(Ns3Config, RejectsUnknownMisplacedAndDoubleSetKeys) {
  const std::string typo = error_of(make({{"rx_gain", "-10"}}));
  EXPECT_NE(typo.find("'rx_gain'"), std::string::npos) << typo;
  // the log-distance keys do not apply to friis
  EXPECT_NE(error_of(make({{"propagation", "friis"}, {"exponent", "2"}})).find("'exponent'"), std::string::npos);
  // a typed key and an attribute for the same ns-3 attribute
  const std::string twice = error_of(make({{"rx_gain_db", "-10"}, {"attributes.ns3::WifiPhy::RxGain", "-3"}}));
  EXPECT_NE(twice.find("also set by 'rx_gain_db'"), std::string::npos) << twice;
  // the pcap folder is not a user key (the engine hands the run folder to the model)
  const std::string dir = error_of(make({{"pcap", "true"}, {"pcap_dir", "/tmp/run"}}));
  EXPECT_NE(dir.find("field 'pcap_dir'"), std::string::npos) << dir;
  EXPECT_NE(dir.find("unknown field"), std::string::npos) << dir;
}

}  // namespace
}  // namespace skyweave::net_ns3
