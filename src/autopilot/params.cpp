#include "params.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "skyweave/core/assert.hpp"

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

bool Params::set(size_t index, double value) {
  if (index >= kDefs.size() || kDefs[index].read_only || !std::isfinite(value)) return false;
  values_[index] = store_as(kDefs[index].type, value);
  ++generation_;
  return true;
}

}  // namespace skyweave::autopilot
