#pragma once
// The parameter set, named and defaulted as ArduCopter 4.5/4.6 (ArduPilot's parameter docs; SITL values where SITL's
// copter.parm differs, since skyweave emulates SITL). One declarative table (params_table.hpp) gives each
// parameter its name, default, MAVLink type and flags; values are stored as ArduPilot stores them (cm, cdeg...)
// and read through ParamId. A generation counter lets consumers refresh cached SI values only after a change.
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace skyweave::autopilot {

enum class ParamType : uint8_t { Int8 = 2, Int16 = 4, Int32 = 6, Float = 9 };  // MAV_PARAM_TYPE

// X(Id, "NAME", default, type, read_only)
#define SKYWEAVE_PARAM_LIST(X) SKYWEAVE_PARAM_TABLE(X)
#include "params_table.hpp"

enum class ParamId : uint16_t {
#define SKYWEAVE_PARAM_ENUM(id, name, def, type, ro) id,
  SKYWEAVE_PARAM_LIST(SKYWEAVE_PARAM_ENUM)
#undef SKYWEAVE_PARAM_ENUM
  kCount
};

struct ParamDef {
  const char* name;
  double default_value;
  ParamType type;
  bool read_only;
};

class Params {
 public:
  Params();

  double get(ParamId id) const { return values_[static_cast<size_t>(id)]; }
  int get_int(ParamId id) const { return static_cast<int>(values_[static_cast<size_t>(id)]); }
  /// Sets by id (internal use, e.g. SCHED_LOOP_RATE from the config); ignores read-only.
  void set_internal(ParamId id, double value);

  size_t count() const { return values_.size(); }
  /// Index of a parameter by its exact ArduPilot name.
  std::optional<size_t> find(std::string_view name) const;
  const ParamDef& def(size_t index) const;
  double value(size_t index) const { return values_[index]; }
  /// Stores a new value as ArduPilot would (rounded for integer types, clamped to the type's range).
  /// Returns false (value unchanged) for read-only parameters or non-finite values.
  bool set(size_t index, double value);
  /// Bumped on every change.
  uint32_t generation() const { return generation_; }

 private:
  std::vector<double> values_;
  uint32_t generation_ = 0;
};

}  // namespace skyweave::autopilot
