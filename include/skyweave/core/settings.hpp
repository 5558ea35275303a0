#pragma once
// Typed access to user-supplied key/value settings (network-model settings, mission parameters) that
// remembers where each value came from, so a bad value is reported with file, line and field. Which keys
// were read is recorded in a separate KeyUse, so a loaded scenario's settings never change.
// Nested YAML keys are flattened with dots ("ns3.attributes.ns3::WifiPhy::RxGain").
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace skyweave {

/// Bad user input. what() is a complete message: "file:line: field 'x': problem".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The keys a consumer asked one Settings for, present or not. Kept apart from the values, so reading never changes
/// the Settings: each validation pass (a network model or mission being built) brings its own tracker. The keys
/// asked for but absent are what a misspelt key was probably meant to be.
class KeyUse {
 public:
  void mark(const std::string& key) { keys_.insert(key); }
  bool used(const std::string& key) const { return keys_.count(key) != 0; }
  const std::set<std::string>& keys() const { return keys_; }

 private:
  std::set<std::string> keys_;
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

  /// The same values, read through `use`: every key a getter of the view asks for is recorded there, so
  /// reject_unused() can name the keys nobody read. `use` must outlive the view; these values stay untouched.
  Settings tracked_by(KeyUse& use) const;

  // Getters throw ConfigError on a value of the wrong type or range, and record the key in the view's tracker.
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

  /// Throws ConfigError naming the first key no getter of this view asked for (catches typos in scenario
  /// files), with the asked-for keys closest to it as a suggestion. Only for views made by tracked_by() (asserts
  /// otherwise).
  void reject_unused() const;
  /// Records every key under a prefix as read (for settings consumed as a subtree).
  void mark_used_prefix(const std::string& prefix) const;

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

 private:
  const Value* find(const std::string& key) const;
  void record(const std::string& key) const;
  std::string context_;
  std::map<std::string, Value> values_;
  KeyUse* use_ = nullptr;  // not owned; null for the values themselves (e.g. a loaded scenario's)
};

}  // namespace skyweave
