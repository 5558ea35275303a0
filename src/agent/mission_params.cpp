#include "skyweave/agent/mission_params.hpp"

#include <cstdio>
#include <stdexcept>
#include <string_view>

#include "skyweave/core/suggest.hpp"

namespace skyweave::agent {
namespace {

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

ParamSpec make(std::string name, ParamType type, ParamSpec::Value fallback, std::string help, std::string unit) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = type;
  s.fallback = std::move(fallback);
  s.help = std::move(help);
  s.unit = std::move(unit);
  return s;
}

/// The same getter (and so the same error message) a hand-written read_params used for this declaration.
ParamSpec::Value read_one(const ParamSpec& s, const Settings& p) {
  switch (s.type) {
    case ParamType::Number:
      if (s.min && s.max) return p.get_double_in(s.name, std::get<double>(s.fallback), *s.min, *s.max);
      return p.get_double(s.name, std::get<double>(s.fallback));
    case ParamType::Integer:
      return p.get_int(s.name, std::get<long long>(s.fallback));
    case ParamType::Bool:
      return p.get_bool(s.name, std::get<bool>(s.fallback));
    case ParamType::Text:
      if (s.required) return p.require_string(s.name);
      return p.get_string(s.name, std::get<std::string>(s.fallback));
    case ParamType::Choice:
      return p.get_choice(s.name, std::get<std::string>(s.fallback), s.choices);
  }
  throw std::logic_error("unknown ParamType");
}

/// Integers are range-checked after every parameter was read, as the hand-written readers did.
void check_integer_range(const ParamSpec& s, long long v, const Settings& p) {
  const bool low = s.min && static_cast<double>(v) < *s.min;
  const bool high = s.max && static_cast<double>(v) > *s.max;
  if (!low && !high) return;
  std::string problem = s.max ? "must be " + s.range_text() : "must be at least " + format_number(*s.min);
  if (!s.range_note.empty()) problem += " (" + s.range_note + ")";
  p.fail(s.name, problem);
}

}  // namespace

ParamSpec ParamSpec::number(std::string name, double fallback, std::string help, std::string unit) {
  return make(std::move(name), ParamType::Number, fallback, std::move(help), std::move(unit));
}
ParamSpec ParamSpec::integer(std::string name, long long fallback, std::string help, std::string unit) {
  return make(std::move(name), ParamType::Integer, fallback, std::move(help), std::move(unit));
}
ParamSpec ParamSpec::flag(std::string name, bool fallback, std::string help) {
  return make(std::move(name), ParamType::Bool, fallback, std::move(help), {});
}
ParamSpec ParamSpec::text(std::string name, std::string fallback, std::string help) {
  return make(std::move(name), ParamType::Text, std::move(fallback), std::move(help), {});
}
ParamSpec ParamSpec::required_text(std::string name, std::string help) {
  ParamSpec s = make(std::move(name), ParamType::Text, std::string{}, std::move(help), {});
  s.required = true;
  return s;
}
ParamSpec ParamSpec::choice(std::string name, std::string fallback, std::vector<std::string> choices,
                            std::string help) {
  ParamSpec s = make(std::move(name), ParamType::Choice, std::move(fallback), std::move(help), {});
  s.choices = std::move(choices);
  return s;
}

ParamSpec ParamSpec::in(double lo, double hi, std::string note) && {
  min = lo;
  max = hi;
  range_note = std::move(note);
  return std::move(*this);
}
ParamSpec ParamSpec::at_least(double lo) && {
  min = lo;
  return std::move(*this);
}

std::string ParamSpec::type_name() const {
  switch (type) {
    case ParamType::Number: return "number";
    case ParamType::Integer: return "integer";
    case ParamType::Bool: return "bool";
    case ParamType::Text: return "text";
    case ParamType::Choice: return "choice";
  }
  return "?";
}

std::string ParamSpec::default_text() const {
  if (required) return "(required)";
  if (const auto* d = std::get_if<double>(&fallback)) return format_number(*d);
  if (const auto* i = std::get_if<long long>(&fallback)) return std::to_string(*i);
  if (const auto* b = std::get_if<bool>(&fallback)) return *b ? "true" : "false";
  return std::get<std::string>(fallback);
}

std::string ParamSpec::range_text() const {
  if (type == ParamType::Choice) return join(choices);
  if (min && max) return format_number(*min) + ".." + format_number(*max);
  if (min) return ">= " + format_number(*min);
  if (max) return "<= " + format_number(*max);
  return "";
}

const ParamSpec::Value& ParamValues::at(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error("mission parameter '" + name + "' is not declared");
  return it->second;
}
template <typename T>
static const T& typed(const ParamSpec::Value& v, const std::string& name) {
  if (const T* p = std::get_if<T>(&v)) return *p;
  throw std::logic_error("mission parameter '" + name + "' is read with the wrong type");
}
double ParamValues::number(const std::string& name) const { return typed<double>(at(name), name); }
long long ParamValues::integer(const std::string& name) const { return typed<long long>(at(name), name); }
bool ParamValues::flag(const std::string& name) const { return typed<bool>(at(name), name); }
const std::string& ParamValues::text(const std::string& name) const { return typed<std::string>(at(name), name); }

ParamValues ParamSpecs::read(const Settings& params) const {
  ParamValues out;
  for (const auto& s : specs_) out.put(s.name, read_one(s, params));
  for (const auto& s : specs_) {
    if (s.type == ParamType::Integer) check_integer_range(s, out.integer(s.name), params);
  }
  return out;
}

std::string ParamSpecs::names() const {
  std::vector<std::string> n;
  for (const auto& s : specs_) n.push_back(s.name);
  return join(n);
}

void ParamSpecs::reject_undeclared(const Settings& params) const {
  for (const auto& [key, value] : params.values()) {
    bool declared = false;
    for (const auto& s : specs_) declared = declared || s.name == key;
    if (declared) continue;
    std::vector<std::string_view> candidates;
    for (const auto& s : specs_) candidates.push_back(s.name);
    const std::string hint = did_you_mean(key, candidates);
    params.fail(key, (hint.empty() ? "unknown field (misspelt?)" : "unknown field" + hint) + "; expected one of: " + names());
  }
}

}  // namespace skyweave::agent
