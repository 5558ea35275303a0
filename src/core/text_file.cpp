#include "skyweave/core/text_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "skyweave/core/settings.hpp"

namespace skyweave {

namespace {
struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
}  // namespace

std::string read_text_file(const std::string& path, std::string_view what, size_t max_bytes) {
  const std::string kind(what);
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) throw ConfigError(path + ": cannot open " + kind + ": " + std::strerror(errno));
  std::string text;
  char buf[65536];
  for (;;) {
    const size_t n = std::fread(buf, 1, sizeof buf, f.get());
    if (n == 0) break;
    if (text.size() + n > max_bytes)
      throw ConfigError(path + ": " + kind + " is larger than " + std::to_string(max_bytes >> 20) +
                        " MiB; not a file skyweave reads");
    text.append(buf, n);
  }
  if (std::ferror(f.get())) {
    // reading a directory fails with EISDIR on Linux
    const std::string reason = errno == EISDIR ? "it is a directory" : std::strerror(errno);
    throw ConfigError(path + ": cannot read " + kind + ": " + reason);
  }
  return text;
}

size_t find_invalid_utf8(std::string_view s) {
  size_t i = 0;
  while (i < s.size()) {
    const auto b = static_cast<unsigned char>(s[i]);
    size_t len = 0;
    unsigned min = 0, cp = 0;
    if (b < 0x80) {
      ++i;
      continue;
    } else if ((b & 0xE0) == 0xC0) {
      len = 2, min = 0x80, cp = b & 0x1F;
    } else if ((b & 0xF0) == 0xE0) {
      len = 3, min = 0x800, cp = b & 0x0F;
    } else if ((b & 0xF8) == 0xF0) {
      len = 4, min = 0x10000, cp = b & 0x07;
    } else {
      return i;  // a continuation byte first, or 0xF8..0xFF
    }
    if (i + len > s.size()) return i;
    for (size_t k = 1; k < len; ++k) {
      const auto c = static_cast<unsigned char>(s[i + k]);
      if ((c & 0xC0) != 0x80) return i;
      cp = (cp << 6) | (c & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return i;
    i += len;
  }
  return std::string_view::npos;
}

}  // namespace skyweave
