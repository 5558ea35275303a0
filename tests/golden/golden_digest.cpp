// skyweave_golden: digests of a run folder, checked against a checked-in digest file.
//
//   skyweave_golden write DIGEST_FILE RUN_DIR [TITLE]   writes the digests of every file in RUN_DIR
//   skyweave_golden check DIGEST_FILE RUN_DIR           exit 0 when RUN_DIR matches, 1 with a summary otherwise
//
// Every output file is split into rows (CSV/JSON: lines; tlog: one record = 8-byte timestamp + frame; pcap: one
// packet record). The digest keeps, per file, the SHA-256 of the whole (normalised) content, the row count and a
// 32-bit hash per row, so a mismatch can say which file and which row first differs without checking in the
// outputs themselves. summary.json is normalised first: its wall-clock fields (wall_time_s, speed_x_real_time)
// are the only ones that may change between identical runs.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "skyweave/core/time.hpp"
#include "skyweave/mavlink/sha256.hpp"

namespace fs = std::filesystem;
namespace {

struct FileDigest {
  std::string sha256;
  std::vector<uint32_t> row_hashes;
};
using RunDigest = std::map<std::string, FileDigest>;  // file name -> digest, sorted

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string hex(std::span<const uint8_t> bytes) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (uint8_t b : bytes) {
    out += digits[b >> 4];
    out += digits[b & 15];
  }
  return out;
}

std::span<const uint8_t> as_bytes(std::string_view s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

uint32_t row_hash(std::string_view row) {
  const auto d = skyweave::mavlink::sha256(as_bytes(row));
  return (uint32_t(d[0]) << 24) | (uint32_t(d[1]) << 16) | (uint32_t(d[2]) << 8) | d[3];
}

std::string normalise_summary(const std::string& text) {
  auto j = nlohmann::ordered_json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return text;  // not JSON: compare it as written
  j.erase("wall_time_s");
  j.erase("speed_x_real_time");
  return j.dump(2) + "\n";
}

std::vector<std::string_view> split_lines(std::string_view s) {
  std::vector<std::string_view> rows;
  size_t start = 0;
  while (start < s.size()) {
    const size_t nl = s.find('\n', start);
    const size_t end = nl == std::string_view::npos ? s.size() : nl + 1;
    rows.push_back(s.substr(start, end - start));
    start = end;
  }
  return rows;
}

// A tlog record is an 8-byte timestamp and one MAVLink frame: v2 (0xFD) is 12 + payload bytes (+13 signed),
// v1 (0xFE) is 8 + payload bytes (MAVLink serialization spec). Unknown bytes end the split: the rest is one row.
std::vector<std::string_view> split_tlog(std::string_view s) {
  std::vector<std::string_view> rows;
  size_t at = 0;
  while (at < s.size()) {
    size_t len = s.size() - at;
    if (len >= 8 + 3) {
      const auto magic = static_cast<uint8_t>(s[at + 8]);
      const auto payload = static_cast<uint8_t>(s[at + 9]);
      if (magic == 0xFD) {
        const bool is_signed = (static_cast<uint8_t>(s[at + 10]) & 0x01) != 0;
        len = std::min(len, size_t(8 + 12 + payload + (is_signed ? 13 : 0)));
      } else if (magic == 0xFE) {
        len = std::min(len, size_t(8 + 8 + payload));
      }
    }
    rows.push_back(s.substr(at, len));
    at += len;
  }
  return rows;
}

// pcap (libpcap format): a 24-byte global header, then records of a 16-byte header whose incl_len (bytes 8..11,
// in the file's byte order) gives the captured length.
std::vector<std::string_view> split_pcap(std::string_view s) {
  std::vector<std::string_view> rows;
  if (s.size() < 24) return {s};
  const bool swapped = static_cast<uint8_t>(s[0]) == 0xA1;  // big-endian file on a little-endian reader
  rows.push_back(s.substr(0, 24));
  size_t at = 24;
  while (at < s.size()) {
    size_t len = s.size() - at;
    if (len >= 16) {
      const auto* b = reinterpret_cast<const uint8_t*>(s.data() + at + 8);
      const uint32_t incl = swapped ? (uint32_t(b[0]) << 24 | uint32_t(b[1]) << 16 | uint32_t(b[2]) << 8 | b[3])
                                    : (uint32_t(b[3]) << 24 | uint32_t(b[2]) << 16 | uint32_t(b[1]) << 8 | b[0]);
      len = std::min(len, size_t(16) + incl);
    }
    rows.push_back(s.substr(at, len));
    at += len;
  }
  return rows;
}

std::vector<std::string_view> split_rows(const std::string& name, std::string_view content) {
  if (name.ends_with(".tlog")) return split_tlog(content);
  if (name.ends_with(".pcap")) return split_pcap(content);
  return split_lines(content);
}

std::string content_of(const fs::path& p) {
  std::string text = read_bytes(p);
  if (p.filename() == "summary.json") text = normalise_summary(text);
  return text;
}

RunDigest digest_run(const fs::path& dir) {
  RunDigest run;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    const std::string text = content_of(entry.path());
    FileDigest d;
    d.sha256 = hex(skyweave::mavlink::sha256(as_bytes(text)));
    for (std::string_view row : split_rows(name, text)) d.row_hashes.push_back(row_hash(row));
    run[name] = std::move(d);
  }
  return run;
}

constexpr size_t kHashesPerLine = 12;

void write_digest(const fs::path& file, const RunDigest& run, const std::string& title) {
  std::ofstream out(file);
  out << "# skyweave golden digests: " << title << "\n"
      << "# Regenerate after an intentional behaviour change with scripts/golden --update, and say why in the commit.\n";
  char buf[16];
  for (const auto& [name, d] : run) {
    out << "file " << name << " rows " << d.row_hashes.size() << " sha256 " << d.sha256 << "\n";
    for (size_t i = 0; i < d.row_hashes.size(); i += kHashesPerLine) {
      out << " ";
      for (size_t k = i; k < std::min(i + kHashesPerLine, d.row_hashes.size()); ++k) {
        std::snprintf(buf, sizeof buf, " %08x", d.row_hashes[k]);
        out << buf;
      }
      out << "\n";
    }
  }
}

RunDigest read_digest(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  RunDigest run;
  FileDigest* current = nullptr;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    if (line.rfind("file ", 0) == 0) {
      std::string word, name, rows_word, sha_word;
      size_t rows = 0;
      s >> word >> name >> rows_word >> rows >> sha_word;
      current = &run[name];
      s >> current->sha256;
      current->row_hashes.reserve(rows);
      continue;
    }
    if (!current) throw std::runtime_error(file.string() + ": row hashes before any 'file' line");
    std::string h;
    while (s >> h) current->row_hashes.push_back(static_cast<uint32_t>(std::stoul(h, nullptr, 16)));
  }
  return run;
}

// A short printable view of one row of the new output (text as is, binary as hex).
std::string show_row(const std::string& name, std::string_view row) {
  if (name.ends_with(".tlog") && row.size() >= 8 + 10 && static_cast<uint8_t>(row[8]) == 0xFD) {
    // timestamp (big-endian µs) and message id (3 bytes little-endian at frame offset 7) of a MAVLink 2 record
    uint64_t us = 0;
    for (int i = 0; i < 8; ++i) us = (us << 8) | static_cast<uint8_t>(row[i]);
    const auto* f = reinterpret_cast<const uint8_t*>(row.data() + 8);
    const uint32_t msgid = f[7] | (uint32_t(f[8]) << 8) | (uint32_t(f[9]) << 16);
    char buf[96];
    std::snprintf(buf, sizeof buf, "record at t=%.6f s, msgid %u, %zu-byte frame",
                  (static_cast<double>(us) - static_cast<double>(skyweave::kSimEpochUnixUs)) * 1e-6, msgid,
                  row.size() - 8);
    return buf;
  }
  if (name.ends_with(".tlog") || name.ends_with(".pcap")) {
    const size_t n = std::min<size_t>(row.size(), 32);
    return hex(as_bytes(row.substr(0, n))) + (row.size() > n ? "..." : "") + " (" + std::to_string(row.size()) +
           " bytes)";
  }
  std::string text(row.substr(0, std::min<size_t>(row.size(), 200)));
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

// One line (or two) saying how `name` differs between the digest and the run.
std::string describe_difference(const fs::path& dir, const std::string& name, const FileDigest& want,
                                const FileDigest& got) {
  const std::string text = content_of(dir / name);
  const auto rows = split_rows(name, text);
  size_t i = 0;
  while (i < want.row_hashes.size() && i < got.row_hashes.size() && want.row_hashes[i] == got.row_hashes[i]) ++i;
  std::ostringstream s;
  s << "  " << name << ": first differing row " << (i + 1) << " (rows: golden " << want.row_hashes.size()
    << ", now " << got.row_hashes.size() << ")\n";
  if (i < rows.size())
    s << "    now:    " << show_row(name, rows[i]) << "\n";
  else
    s << "    now:    (the file ends here)\n";
  if (i > 0) s << "    after:  " << show_row(name, rows[i - 1]) << "\n";
  return s.str();
}

int check(const fs::path& digest_file, const fs::path& dir) {
  const RunDigest want = read_digest(digest_file);
  const RunDigest got = digest_run(dir);
  std::string report;
  size_t differing = 0;
  for (const auto& [name, w] : want) {
    auto it = got.find(name);
    if (it == got.end()) {
      report += "  " + name + ": missing from the run\n";
      ++differing;
    } else if (it->second.sha256 != w.sha256) {
      report += describe_difference(dir, name, w, it->second);
      ++differing;
    }
  }
  for (const auto& [name, g] : got) {
    if (want.count(name)) continue;
    report += "  " + name + ": not in the golden digests (a new output file)\n";
    ++differing;
  }
  if (differing == 0) {
    std::cout << "golden: " << want.size() << " files match " << digest_file.filename().string() << "\n";
    return 0;
  }
  std::cout << "golden: " << differing << " of " << std::max(want.size(), got.size()) << " files differ from "
            << digest_file.string() << " (run folder " << dir.string() << ")\n"
            << report
            << "If the change is intended, regenerate with scripts/golden --update and say why in the commit.\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4 || (std::string(argv[1]) != "write" && std::string(argv[1]) != "check")) {
    std::cerr << "usage: skyweave_golden write|check DIGEST_FILE RUN_DIR [TITLE]\n";
    return 2;
  }
  try {
    const std::string mode = argv[1];
    if (!fs::is_directory(argv[3])) {
      std::cerr << "skyweave_golden: " << argv[3] << " is not a run folder\n";
      return 2;
    }
    if (mode == "write") {
      write_digest(argv[2], digest_run(argv[3]), argc > 4 ? argv[4] : fs::path(argv[2]).stem().string());
      return 0;
    }
    return check(argv[2], argv[3]);
  } catch (const std::exception& e) {
    std::cerr << "skyweave_golden: " << e.what() << "\n";
    return 2;
  }
}
