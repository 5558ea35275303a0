#pragma once
// The optional ns-3.37 network backend ("ns3"): one ns-3 node per MAV on a shared 802.11b ad-hoc channel,
// driven in lock-step by advance_to(). ns-3 is GPL-2.0-only and process-global, so this header includes no
// ns-3 header (the model is a pimpl) and at most one instance may exist per process at a time.
// Settings keys (under `network:`) are documented in src/net_ns3/ns3_config.hpp.
#include <memory>
#include <string>

#include "skyweave/core/rng.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/net/network_model.hpp"

namespace skyweave::net {
class NetworkRegistry;
}

namespace skyweave::net_ns3 {

/// Builds the ns-3 model from `network:` settings (the `model` key is the caller's). Throws ConfigError on
/// bad settings, including unknown ns-3 attribute names under `attributes.`. Aborts if another instance is
/// alive in this process (ns-3's simulator, node list and attribute defaults are global). `run_dir` is where
/// `pcap: true` writes its files (the engine's run folder); pcap: true without one is a ConfigError.
std::unique_ptr<net::NetworkModel> make_ns3_network_model(const Settings& settings, const RngStreams& streams,
                                                          const std::string& run_dir = {});

/// Registers make_ns3_network_model under "ns3" (defined only when the net component, which owns the
/// registry, is part of the build).
void register_ns3_network_model(net::NetworkRegistry& registry);

}  // namespace skyweave::net_ns3
