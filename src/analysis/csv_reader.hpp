#pragma once
// Reading one CSV file of a run folder row by row, naming file and line in every error (ConfigError).
#include <charconv>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "skyweave/analysis/run_data.hpp"

namespace skyweave::analysis::detail {

/// Calls on_header(columns) for the first line and on_row(columns) for every non-empty line after it; a row with
/// fewer than min_columns columns, or whose on_row throws, is a ConfigError "<path>:<line>: ...". A missing file is
/// one too when `required`, else nothing is read.
template <class H, class F>
void read_csv(const std::string& path, size_t min_columns, H&& on_header, F&& on_row, bool required = true) {
  std::ifstream in(path);
  if (!in) {
    if (required) throw ConfigError(path + ": cannot open (is this a skyweave run folder?)");
    return;
  }
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    auto cols = split_csv_line(line);
    if (lineno == 1) {
      on_header(cols);
      continue;
    }
    if (cols.size() < min_columns)
      throw ConfigError(path + ":" + std::to_string(lineno) + ": expected " + std::to_string(min_columns) + " columns, got " +
                        std::to_string(cols.size()));
    try {
      on_row(cols);
    } catch (const ConfigError& e) {
      throw ConfigError(path + ":" + std::to_string(lineno) + ": " + e.what());
    } catch (const std::exception& e) {
      throw ConfigError(path + ":" + std::to_string(lineno) + ": malformed row (" + e.what() + ")");
    }
  }
}

/// Column name -> index of a header line: a repeated name or a missing required one is a ConfigError "<path>:1: ...".
inline std::map<std::string, size_t> column_index(const std::vector<std::string>& header,
                                                 std::initializer_list<const char*> required, const std::string& path) {
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < header.size(); ++i)
    if (const auto [at, fresh] = index.emplace(header[i], i); !fresh)
      throw ConfigError(path + ":1: column '" + header[i] + "' appears twice (columns " + std::to_string(at->second + 1) +
                        " and " + std::to_string(i + 1) + ")");
  for (const char* name : required)
    if (!index.count(name)) throw ConfigError(path + ":1: missing column '" + std::string(name) + "'");
  return index;
}

/// A whole field as a number: "12abc", "" or " 12" is a ConfigError naming the column, never a silent 12 or 0
/// (std::stod stops at the first character it cannot read). "nan" and "inf" are numbers, as the writers print them.
inline double number(const std::string& s, const char* column) {
  double v = 0;
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (s.empty() || ec != std::errc() || ptr != end)
    throw ConfigError("column '" + std::string(column) + "': not a number: '" + s + "'");
  return v;
}

/// An empty field is "no value" (a packet never received has no rx_time_s); anything else must be a whole number.
inline std::optional<double> optional_number(const std::string& s, const char* column) {
  if (s.empty()) return std::nullopt;
  return number(s, column);
}

/// A whole field as an integer of type T, range-checked: "70000" is not a 16-bit MAV id, "-1" not a count.
template <class T>
T integer(const std::string& s, const char* column) {
  static_assert(std::is_integral_v<T>);
  T v{};
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (ec == std::errc::result_out_of_range)
    throw ConfigError("column '" + std::string(column) + "': " + s + " is out of range (" +
                      std::to_string(std::numeric_limits<T>::min()) + ".." + std::to_string(std::numeric_limits<T>::max()) + ")");
  if (s.empty() || ec != std::errc() || ptr != end)
    throw ConfigError("column '" + std::string(column) + "': not a whole number: '" + s + "'");
  return v;
}

}  // namespace skyweave::analysis::detail
