#include "number_text.hpp"

#include <charconv>
#include <cfloat>
#include <cmath>
#include <cstdlib>

namespace skyweave::mission::detail {

std::string format_float(float v) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string format_double(double v) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

double float_as_double(float v) {
  if (!std::isfinite(v)) return static_cast<double>(v);
  double d = 0.0;
  const std::string s = format_float(v);
  std::from_chars(s.data(), s.data() + s.size(), d);
  return d;
}

bool parse_double(std::string_view text, double& out) {
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, out);
  return r.ec == std::errc() && r.ptr == end;
}

bool fits_float(double v) { return std::isnan(v) || std::abs(v) <= static_cast<double>(FLT_MAX); }

bool parse_int(std::string_view text, long long& out) {
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, out);
  return r.ec == std::errc() && r.ptr == end;
}

}  // namespace skyweave::mission::detail
