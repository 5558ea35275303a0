#pragma once
// A mission's parameters, declared once (name, type, default, range, help, unit). The declaration reads the
// vehicle's `params:` through Settings' getters (so errors stay "file:line: field 'x': problem"), lets the
// registry name the expected keys when a key is unknown, and prints `skyweave list` and the README's table.
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "skyweave/core/settings.hpp"

namespace skyweave::agent {

enum class ParamType { Number, Integer, Bool, Text, Choice };

struct ParamSpec {
  using Value = std::variant<double, long long, bool, std::string>;

  std::string name;
  ParamType type = ParamType::Number;
  Value fallback = 0.0;        // the default; ignored when `required`
  bool required = false;       // a Text without default (ConfigError when missing)
  std::optional<double> min;   // inclusive; Number and Integer only
  std::optional<double> max;
  std::vector<std::string> choices;  // Choice only
  std::string range_note;            // appended to an Integer's range error, e.g. "probe header is 6 bytes"
  std::string help;
  std::string unit;

  /// Builders: number("altitude_m", 5.0, "climb to", "m").in(1, 500).
  static ParamSpec number(std::string name, double fallback, std::string help, std::string unit = {});
  static ParamSpec integer(std::string name, long long fallback, std::string help, std::string unit = {});
  static ParamSpec flag(std::string name, bool fallback, std::string help);
  static ParamSpec text(std::string name, std::string fallback, std::string help);
  static ParamSpec required_text(std::string name, std::string help);
  static ParamSpec choice(std::string name, std::string fallback, std::vector<std::string> choices, std::string help);
  ParamSpec in(double lo, double hi, std::string note = {}) &&;
  ParamSpec at_least(double lo) &&;

  std::string type_name() const;     // "number", "integer", "bool", "text", "choice"
  std::string default_text() const;  // "5", "cw", "true"; "(required)" when required
  std::string range_text() const;    // "1..500", ">= 1", "cw, ccw"; "" when unbounded
};

/// What ParamSpecs::read() found: every declared parameter, given or defaulted. Asking for an undeclared
/// name or the wrong type is a programming error (std::logic_error).
class ParamValues {
 public:
  void put(const std::string& name, ParamSpec::Value v) { values_[name] = std::move(v); }
  double number(const std::string& name) const;
  long long integer(const std::string& name) const;
  bool flag(const std::string& name) const;
  const std::string& text(const std::string& name) const;

 private:
  const ParamSpec::Value& at(const std::string& name) const;
  std::map<std::string, ParamSpec::Value> values_;
};

class ParamSpecs {
 public:
  ParamSpecs() = default;
  ParamSpecs(std::initializer_list<ParamSpec> specs) : specs_(specs) {}

  /// Reads every declared parameter in declaration order, then checks integer ranges (ConfigError).
  ParamValues read(const Settings& params) const;
  /// ConfigError naming the first key of `params` that is not declared, with the declared names.
  void reject_undeclared(const Settings& params) const;

  const std::vector<ParamSpec>& specs() const { return specs_; }
  bool empty() const { return specs_.empty(); }
  std::string names() const;  // "a, b, c"

 private:
  std::vector<ParamSpec> specs_;
};

}  // namespace skyweave::agent
