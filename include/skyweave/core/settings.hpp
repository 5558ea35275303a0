#pragma once
// Typed access to user-supplied key/value settings (network-model settings, mission parameters) that
// remembers where each value came from, so a bad value is reported with file, line and field.
// Nested YAML keys are flattened with dots ("ns3.attributes.ns3::WifiPhy::RxGain").
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace skyweave {

/// Bad user input. what() is a complete message: "file:line: field 'x': problem".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Settings {
 public:
  struct Value {
    std::string text;
    std::string where;  // "file:line" or "--set" etc.
  };

  /// `context` names the owner in messages, e.g. "network" or "vehicle 2 mission".
  explicit Settings(std::string context = {}) : context_(std::move(context)) {}

  void set(const std::string& key, std::string text, std::string where);
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  const std::map<std::string, Value>& values() const { return values_; }
  const std::string& context() const { return context_; }

  // Getters mark the key as used; they throw ConfigError on a value of the wrong type or range.
  std::string get_string(const std::string& key, const std::string& fallback) const;
  double get_double(const std::string& key, double fallback) const;
  double get_double_in(const std::string& key, double fallback, double lo, double hi) const;
  long long get_int(const std::string& key, long long fallback) const;
  bool get_bool(const std::string& key, bool fallback) const;
  std::string require_string(const std::string& key) const;
  /// One of `choices`, else ConfigError listing them.
  std::string get_choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& choices) const;
  /// Keys under a prefix (with the prefix and its dot removed), e.g. attributes of "ns3.attributes".
  std::map<std::string, Value> subtree(const std::string& prefix) const;

  /// Throws ConfigError naming the first key no getter asked for (catches typos in scenario files).
  void reject_unused() const;
  /// Marks every key under a prefix as used (for settings consumed as a subtree).
  void mark_used_prefix(const std::string& prefix) const;

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

 private:
  const Value* find(const std::string& key) const;
  std::string context_;
  std::map<std::string, Value> values_;
  mutable std::map<std::string, bool> used_;
};

}  // namespace skyweave
