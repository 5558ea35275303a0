#pragma once
// Line numbers of the values in a JSON text, keyed by JSON pointer ("/mission/items/3/params"), so errors found
// after parsing can say where they are (nlohmann::json 3.11 keeps no source positions).
#include <string>
#include <string_view>
#include <unordered_map>

namespace skyweave::mission::detail {

class JsonLines {
 public:
  /// `text` must already be valid JSON. Values nested deeper than `max_depth` are skipped (not recorded).
  explicit JsonLines(std::string_view text, int max_depth = 8);
  /// Line (1-based) where the value at `pointer` starts; falls back to the nearest recorded ancestor.
  int line_of(std::string pointer) const;

 private:
  void value(std::string& path, int depth);
  void skip_value();
  void skip_ws();
  std::string read_string();

  std::string_view text_;
  size_t pos_ = 0;
  int line_ = 1;
  int max_depth_;
  std::unordered_map<std::string, int> lines_;
};

/// Line (1-based) of byte offset `offset` in `text`.
int line_at_offset(std::string_view text, size_t offset);

}  // namespace skyweave::mission::detail
