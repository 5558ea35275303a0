#pragma once
// radio: 802.15.4 of the ns-3 backend (ns-3.37 lr-wpan). Private to net_ns3.
#include <memory>

#include "ns3_config.hpp"
#include "skyweave/core/rng.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/net/network_model.hpp"

namespace skyweave::net_ns3 {

/// `cfg` parsed from `settings` with cfg.radio == Ns3Radio::LrWpan; attribute defaults are applied here.
std::unique_ptr<net::NetworkModel> make_lrwpan_network_model(Ns3Config cfg, const Settings& settings,
                                                             const RngStreams& streams);

}  // namespace skyweave::net_ns3
