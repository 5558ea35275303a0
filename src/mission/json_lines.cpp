#include "json_lines.hpp"

namespace skyweave::mission::detail {

JsonLines::JsonLines(std::string_view text, int max_depth) : text_(text), max_depth_(max_depth) {
  std::string path;
  skip_ws();
  if (pos_ < text_.size()) value(path, 0);
}

int JsonLines::line_of(std::string pointer) const {
  while (true) {
    auto it = lines_.find(pointer);
    if (it != lines_.end()) return it->second;
    if (pointer.empty()) return 1;
    pointer.erase(pointer.rfind('/'));
  }
}

void JsonLines::skip_ws() {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == '\n') ++line_;
    else if (c != ' ' && c != '\t' && c != '\r') return;
    ++pos_;
  }
}

std::string JsonLines::read_string() {
  // at the opening quote; keys are kept with their escapes undecoded except \" and \\ (enough for pointers)
  std::string s;
  ++pos_;
  while (pos_ < text_.size() && text_[pos_] != '"') {
    if (text_[pos_] == '\\' && pos_ + 1 < text_.size()) ++pos_;
    s.push_back(text_[pos_]);
    ++pos_;
  }
  ++pos_;
  return s;
}

void JsonLines::skip_value() {
  // iterative, so arbitrarily deep input cannot exhaust the stack
  int depth = 0;
  do {
    skip_ws();
    if (pos_ >= text_.size()) return;
    const char c = text_[pos_];
    if (c == '"') {
      read_string();
    } else {
      if (c == '{' || c == '[') ++depth;
      else if (c == '}' || c == ']') --depth;
      ++pos_;
    }
  } while (depth > 0);
}

void JsonLines::value(std::string& path, int depth) {
  lines_.emplace(path, line_);
  const char c = text_[pos_];
  if (depth >= max_depth_ && (c == '{' || c == '[')) {
    skip_value();
    return;
  }
  const size_t base = path.size();
  if (c == '{') {
    ++pos_;
    while (true) {
      skip_ws();
      if (pos_ >= text_.size() || text_[pos_] == '}') break;
      if (text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      std::string key = read_string();
      skip_ws();
      ++pos_;  // ':'
      skip_ws();
      path += '/';
      for (char k : key) {
        if (k == '~') path += "~0";
        else if (k == '/') path += "~1";
        else path += k;
      }
      value(path, depth + 1);
      path.resize(base);
    }
    ++pos_;
  } else if (c == '[') {
    ++pos_;
    size_t index = 0;
    while (true) {
      skip_ws();
      if (pos_ >= text_.size() || text_[pos_] == ']') break;
      if (text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      path += '/';
      path += std::to_string(index++);
      value(path, depth + 1);
      path.resize(base);
    }
    ++pos_;
  } else if (c == '"') {
    read_string();
  } else {
    while (pos_ < text_.size() && text_[pos_] != ',' && text_[pos_] != ']' && text_[pos_] != '}' &&
           text_[pos_] != ' ' && text_[pos_] != '\n' && text_[pos_] != '\r' && text_[pos_] != '\t')
      ++pos_;
  }
}

int line_at_offset(std::string_view text, size_t offset) {
  int line = 1;
  for (size_t i = 0; i < offset && i < text.size(); ++i)
    if (text[i] == '\n') ++line;
  return line;
}

}  // namespace skyweave::mission::detail
