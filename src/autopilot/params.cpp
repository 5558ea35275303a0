#include "params.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <string>

#include "skyweave/autopilot/param_check.hpp"
#include "skyweave/core/assert.hpp"
#include "skyweave/core/suggest.hpp"

namespace skyweave::autopilot {
namespace {

constexpr std::array<ParamDef, static_cast<size_t>(ParamId::kCount)> kDefs{{
#define SKYWEAVE_PARAM_DEF(id, name, def, type, ro) ParamDef{name, def, type, ro},
    SKYWEAVE_PARAM_LIST(SKYWEAVE_PARAM_DEF)
#undef SKYWEAVE_PARAM_DEF
}};

double store_as(ParamType type, double v) {
  switch (type) {
    case ParamType::Int8: return std::clamp(std::round(v), -128.0, 127.0);
    case ParamType::Int16: return std::clamp(std::round(v), -32768.0, 32767.0);
    case ParamType::Int32: return std::clamp(std::round(v), -2147483648.0, 2147483647.0);
    case ParamType::Float: return static_cast<double>(static_cast<float>(v));
  }
  return v;
}

}  // namespace

Params::Params() {
  values_.reserve(kDefs.size());
  for (const ParamDef& d : kDefs) {
    SKYWEAVE_ASSERT(std::strlen(d.name) <= 16, "parameter names fit PARAM_VALUE.param_id");
    values_.push_back(d.default_value);
  }
}

void Params::set_internal(ParamId id, double value) {
  const size_t i = static_cast<size_t>(id);
  values_[i] = store_as(kDefs[i].type, value);
  ++generation_;
}

std::optional<size_t> Params::find(std::string_view name) const {
  for (size_t i = 0; i < kDefs.size(); ++i) {
    if (name == kDefs[i].name) return i;
  }
  return std::nullopt;
}

const ParamDef& Params::def(size_t index) const { return kDefs[index]; }

std::optional<std::string> param_override_problem(std::string_view name, double value) {
  std::string quoted = "'";
  quoted.append(name).append("'");
  const auto it = std::find_if(kDefs.begin(), kDefs.end(), [&](const ParamDef& d) { return name == d.name; });
  if (it == kDefs.end()) {
    std::vector<std::string_view> names;
    for (const ParamDef& d : kDefs) names.emplace_back(d.name);
    return "unknown ArduCopter parameter " + quoted + did_you_mean(name, names);
  }
  if (it->read_only) return "parameter " + quoted + " is read-only";
  if (!std::isfinite(value)) return "parameter " + quoted + ": value is not finite";
  return std::nullopt;
}

bool Params::set(size_t index, double value) {
  if (index >= kDefs.size() || kDefs[index].read_only || !std::isfinite(value)) return false;
  values_[index] = store_as(kDefs[index].type, value);
  ++generation_;
  return true;
}

}  // namespace skyweave::autopilot
