#pragma once
// Shortest round-trip number text for mission files ("0.15", not "0.15000000596046448"), and strict parsing.
#include <cstdint>
#include <string>
#include <string_view>

namespace skyweave::mission::detail {

/// Shortest text that reads back as the same float; "nan" for NaN.
std::string format_float(float v);
/// Shortest text that reads back as the same double; "nan" for NaN.
std::string format_double(double v);
/// The double closest to the shortest decimal form of `v` (so a JSON writer prints 0.15 for 0.15f).
double float_as_double(float v);
/// Whole-string parse (accepts "nan", "inf"); false on anything else.
bool parse_double(std::string_view text, double& out);
/// True for NaN (a mission item's "unset") and finite values a 32-bit float holds; false for infinities and
/// magnitudes above FLT_MAX, which a float field would silently turn into infinity.
bool fits_float(double v);
/// Whole-string decimal integer parse; false on anything else (including "1.0").
bool parse_int(std::string_view text, long long& out);

}  // namespace skyweave::mission::detail
