// "ns3" in the network-model registry. Built only when the net component (which owns the registry) exists.
#include "skyweave/net/registry.hpp"
#include "skyweave/net_ns3/ns3_network_model.hpp"

namespace skyweave::net_ns3 {

void register_ns3_network_model(net::NetworkRegistry& registry) {
  registry.add("ns3", [](const net::ModelContext& ctx) { return make_ns3_network_model(ctx.settings, ctx.streams, ctx.run_dir); });
}

}  // namespace skyweave::net_ns3
