#include "skyweave/core/settings.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "skyweave/core/assert.hpp"
#include "skyweave/core/suggest.hpp"

namespace skyweave {

void Settings::set(const std::string& key, std::string text, std::string where) {
  values_[key] = Value{std::move(text), std::move(where)};
}

Settings Settings::tracked_by(KeyUse& use) const {
  Settings view = *this;
  view.use_ = &use;
  return view;
}

void Settings::record(const std::string& key) const {
  if (use_) use_->mark(key);
}

const Settings::Value* Settings::find(const std::string& key) const {
  record(key);  // absent keys too: they are the candidates for a misspelt one
  auto it = values_.find(key);
  return it == values_.end() ? nullptr : &it->second;
}

void Settings::fail(const std::string& key, const std::string& problem) const {
  std::ostringstream os;
  auto it = values_.find(key);
  if (it != values_.end() && !it->second.where.empty()) os << it->second.where << ": ";
  os << "field '" << key << "'";
  if (!context_.empty()) os << " (" << context_ << ")";
  os << ": " << problem;
  throw ConfigError(os.str());
}

std::string Settings::get_string(const std::string& key, const std::string& fallback) const {
  const Value* v = find(key);
  return v ? v->text : fallback;
}

std::string Settings::require_string(const std::string& key) const {
  const Value* v = find(key);
  if (!v) {
    std::ostringstream os;
    os << "missing required field '" << key << "'";
    if (!context_.empty()) os << " (" << context_ << ")";
    throw ConfigError(os.str());
  }
  return v->text;
}

double Settings::get_double(const std::string& key, double fallback) const {
  const Value* v = find(key);
  if (!v) return fallback;
  const char* s = v->text.c_str();
  char* end = nullptr;
  errno = 0;
  const double d = std::strtod(s, &end);
  if (end == s || *end != '\0' || errno == ERANGE || !std::isfinite(d)) fail(key, "expected a number, got '" + v->text + "'");
  return d;
}

double Settings::get_double_in(const std::string& key, double fallback, double lo, double hi) const {
  const double d = get_double(key, fallback);
  if (d < lo || d > hi) {
    std::ostringstream os;
    os << "value " << d << " is outside [" << lo << ", " << hi << "]";
    fail(key, os.str());
  }
  return d;
}

long long Settings::get_int(const std::string& key, long long fallback) const {
  const Value* v = find(key);
  if (!v) return fallback;
  const char* s = v->text.c_str();
  char* end = nullptr;
  errno = 0;
  const long long i = std::strtoll(s, &end, 10);
  if (end == s || *end != '\0' || errno == ERANGE) fail(key, "expected an integer, got '" + v->text + "'");
  return i;
}

bool Settings::get_bool(const std::string& key, bool fallback) const {
  const Value* v = find(key);
  if (!v) return fallback;
  const std::string& t = v->text;
  if (t == "true" || t == "yes" || t == "on" || t == "1") return true;
  if (t == "false" || t == "no" || t == "off" || t == "0") return false;
  fail(key, "expected true or false, got '" + t + "'");
}

std::string Settings::get_choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& choices) const {
  const std::string v = get_string(key, fallback);
  for (const auto& c : choices)
    if (c == v) return v;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  fail(key, "'" + v + "' is not one of: " + list);
}

std::map<std::string, Settings::Value> Settings::subtree(const std::string& prefix) const {
  std::map<std::string, Value> out;
  const std::string p = prefix + ".";
  for (const auto& [k, v] : values_) {
    if (k.compare(0, p.size(), p) == 0) {
      out[k.substr(p.size())] = v;
      record(k);
    }
  }
  return out;
}

void Settings::mark_used_prefix(const std::string& prefix) const { (void)subtree(prefix); }

void Settings::reject_unused() const {
  SKYWEAVE_ASSERT(use_ != nullptr, "reject_unused() needs a view made by tracked_by()");
  const std::vector<std::string_view> known(use_->keys().begin(), use_->keys().end());
  for (const auto& [k, v] : values_) {
    if (use_->used(k)) continue;
    const std::string hint = did_you_mean(k, known);
    fail(k, hint.empty() ? "unknown field (misspelt?)" : "unknown field" + hint);
  }
}

}  // namespace skyweave
