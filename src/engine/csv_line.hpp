#pragma once
// One CSV line built in a buffer and written with one fwrite: the recorder's rows without printf, whose parsing of
// the format string and locale-aware digit generation were 5-7 % of a swarm run's instructions (issue 12 profile).
// std::to_chars with a precision produces exactly printf's "%.Nf" text in the C locale (C++17 [charconv.to.chars]:
// "as if by printf"), so the files stay byte-identical; csv_line_test.cpp checks that against snprintf.
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "skyweave/core/assert.hpp"

namespace skyweave::engine {

class CsvLine {
 public:
  /// `v` as printf("%.<precision>f", v) would print it.
  CsvLine& fixed(double v, int precision) { return put(std::to_chars(end_, limit(), v, std::chars_format::fixed, precision)); }
  CsvLine& integer(uint64_t v) { return put(std::to_chars(end_, limit(), v)); }
  CsvLine& text(std::string_view s) {
    SKYWEAVE_ASSERT(s.size() <= static_cast<size_t>(limit() - end_), "CSV line longer than its buffer");
    end_ = std::copy(s.begin(), s.end(), end_);
    return *this;
  }
  CsvLine& ch(char c) { return text(std::string_view(&c, 1)); }
  std::string_view view() const { return {buf_, static_cast<size_t>(end_ - buf_)}; }
  /// Appends the line to `out` (reusing its capacity) and starts a new one: rows formatted on worker threads.
  void move_to(std::string& out) {
    out.append(buf_, static_cast<size_t>(end_ - buf_));
    end_ = buf_;
  }
  /// Writes the line (the caller adds the '\n') and starts a new one.
  void write_to(std::FILE* f) {
    std::fwrite(buf_, 1, static_cast<size_t>(end_ - buf_), f);
    end_ = buf_;
  }

 private:
  CsvLine& put(std::to_chars_result r) {
    SKYWEAVE_ASSERT(r.ec == std::errc(), "CSV line longer than its buffer");
    end_ = r.ptr;
    return *this;
  }
  // room for any telemetry or packet row: the longest number is %.8f of DBL_MAX (~320 characters), the text fields
  // are mode and loss-reason names
  static constexpr size_t kCapacity = 4096;
  char* limit() { return buf_ + kCapacity; }
  char buf_[kCapacity];
  char* end_ = buf_;
};

}  // namespace skyweave::engine
