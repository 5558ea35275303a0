#include "ns3_attributes.hpp"

#include <ns3/attribute.h>
#include <ns3/config.h>
#include <ns3/string.h>
#include <ns3/type-id.h>

#include <cstdint>
#include <sstream>
#include <string>

namespace skyweave::net_ns3 {
namespace {

// ns-3's macro-generated DeserializeFromString does `iss >> T` and aborts unless the whole string was read.
template <typename T>
bool reads_whole(const std::string& text) {
  std::istringstream iss(text);
  T v{};
  iss >> v;
  return !iss.fail() && iss.eof();
}

// Time(string) aborts on an unknown unit: "<number>[s|ms|us|ns|ps|fs|min|h|d|y]".
bool is_time(const std::string& text) {
  const auto n = text.find_first_not_of("+-0123456789.eE");
  if (!reads_whole<double>(text.substr(0, n))) return false;
  if (n == std::string::npos) return true;
  const std::string unit = text.substr(n);
  for (const char* u : {"s", "ms", "us", "ns", "ps", "fs", "min", "h", "d", "y"})
    if (unit == u) return true;
  return false;
}

// QueueSize(string) aborts unless it is "<count><unit>": packets (p) or bytes (B), optionally k/K/M prefixed.
bool is_queue_size(const std::string& text) {
  const auto n = text.find_first_not_of("0123456789");
  if (n == 0 || n == std::string::npos) return false;
  const std::string unit = text.substr(n);
  for (const char* u : {"p", "B", "kp", "Kp", "Mp", "kB", "KB", "MB"})
    if (unit == u) return true;
  return false;
}

// EnumChecker's GetUnderlyingTypeInformation() is "Name1|Name2|..."; an unknown name is UB with asserts off.
bool is_enum_name(const std::string& text, const std::string& names) {
  std::istringstream iss(names);
  std::string name;
  while (std::getline(iss, name, '|'))
    if (name == text) return true;
  return false;
}

// Empty string = acceptable, else the problem.
std::string check_value(const std::string& type, const std::string& text, const std::string& underlying) {
  if (type == "StringValue") return "";
  if (text.empty() || text.find_first_of(" \t\r\n") != std::string::npos) return "empty or contains whitespace";
  bool ok = true;
  if (type == "DoubleValue")
    ok = reads_whole<double>(text);
  else if (type == "IntegerValue")
    ok = reads_whole<int64_t>(text);
  else if (type == "UintegerValue")
    ok = text[0] != '-' && reads_whole<uint64_t>(text);
  else if (type == "BooleanValue")
    ok = true;  // BooleanValue rejects bad text itself, without aborting
  else if (type == "TimeValue")
    ok = is_time(text);
  else if (type == "EnumValue")
    ok = is_enum_name(text, underlying);
  else if (type == "DataRateValue")
    ok = true;  // one token; DataRate's parser fails cleanly
  else if (type == "QueueSizeValue")
    ok = is_queue_size(text);
  else
    return "values of type " + type +
           " cannot be set from settings (Double, Integer, Uinteger, Boolean, Time, "
           "String, Enum, DataRate and QueueSize can)";
  return ok ? "" : "'" + text + "' is not a valid " + type + " (" + underlying + ")";
}

// SetDefault only sees attributes declared on that exact TypeId; name the parent that declares it.
std::string declaring_parent(ns3::TypeId tid, const std::string& attr) {
  for (ns3::TypeId t = tid.GetParent(); t != t.GetParent(); t = t.GetParent())
    for (std::size_t j = 0; j < t.GetAttributeN(); ++j)
      if (t.GetAttribute(j).name == attr) return t.GetName();
  return "";
}

// Empty string = set, else the problem.
std::string set_default(const Ns3Attribute& a) {
  const auto pos = a.name.rfind("::");
  const std::string type_name = a.name.substr(0, pos);
  const std::string attr = a.name.substr(pos + 2);
  ns3::TypeId tid;
  if (!ns3::TypeId::LookupByNameFailSafe(type_name, &tid)) return "ns-3 has no TypeId '" + type_name + "'";
  for (std::size_t j = 0; j < tid.GetAttributeN(); ++j) {
    const ns3::TypeId::AttributeInformation info = tid.GetAttribute(j);
    if (info.name != attr) continue;
    if (!(info.flags & ns3::TypeId::ATTR_CONSTRUCT)) return "attribute '" + a.name + "' has no construction default";
    std::string type = info.checker->GetValueTypeName();
    if (type.rfind("ns3::", 0) == 0) type = type.substr(5);
    if (!a.generated) {
      const std::string problem = check_value(type, a.value, info.checker->GetUnderlyingTypeInformation());
      if (!problem.empty()) return problem;
    }
    if (!ns3::Config::SetDefaultFailSafe(a.name, ns3::StringValue(a.value)))
      return "ns-3 rejected '" + a.value + "' (" + info.checker->GetUnderlyingTypeInformation() + ")";
    return "";
  }
  const std::string parent = declaring_parent(tid, attr);
  if (!parent.empty()) return "'" + attr + "' is declared on " + parent + ": use " + parent + "::" + attr;
  return type_name + " has no attribute '" + attr + "'";
}

}  // namespace

void apply_ns3_attributes(const Ns3Config& cfg, const Settings& settings) {
  for (const auto& a : cfg.defaults) {
    const std::string problem = set_default(a);
    if (!problem.empty()) {
      ns3::Config::Reset();
      settings.fail(a.key, problem);
    }
  }
}

}  // namespace skyweave::net_ns3
