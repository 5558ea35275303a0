#pragma once
// `attributes.<ns3::Type::Attribute>: value` settings -> ns-3 Config::SetDefault, validated first: Debian's
// ns-3 aborts the process (NS_ABORT, or UB with asserts off) on a badly formatted value, so values are
// checked here against the attribute's type and only then handed over with SetDefaultFailSafe.
#include "ns3_config.hpp"
#include "skyweave/core/settings.hpp"

namespace skyweave::net_ns3 {

/// Sets every default in cfg.defaults, before anything is built. Throws ConfigError at the attribute's key for an
/// unknown type or attribute (it must be declared on that exact TypeId, as ns-3 requires), a value type we
/// cannot check (supported: Double, Integer, Uinteger, Boolean, Time, String, Enum, DataRate) or a bad value.
/// On error every default set so far is reset.
void apply_ns3_attributes(const Ns3Config& cfg, const Settings& settings);

}  // namespace skyweave::net_ns3
