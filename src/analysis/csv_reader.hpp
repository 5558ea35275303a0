#pragma once
// Reading one CSV file of a run folder row by row, naming file and line in every error (ConfigError).
#include <fstream>
#include <string>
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

}  // namespace skyweave::analysis::detail
