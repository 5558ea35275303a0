#pragma once
// tlog files (as MAVProxy/pymavlink's mavutil and QGroundControl write them): records of an 8-byte big-endian
// timestamp (µs since the Unix epoch) followed by one
// complete raw frame; no file header, no separators. skyweave writes timestamps from simulated time (sim epoch +
// sim time), so identical runs give identical files. The writer stores timestamps exactly as given.
#include <cstdint>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace skyweave::mavlink {

class TlogWriter {
 public:
  /// Creates/truncates `path`; throws skyweave::ConfigError if it cannot be opened.
  explicit TlogWriter(const std::string& path);
  ~TlogWriter();
  TlogWriter(const TlogWriter&) = delete;
  TlogWriter& operator=(const TlogWriter&) = delete;

  /// Appends one record. `frame` is a complete frame (e.g. from FrameBuffer::for_each_frame).
  void write(uint64_t unix_us, std::span<const uint8_t> frame);
  void flush();

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
};

struct TlogRecord {
  uint64_t unix_us = 0;
  std::vector<uint8_t> frame;  // magic through checksum (+ signature)
};

/// Sequential reader for tests and tools. After damage it resyncs on the next position that holds a plausible
/// timestamp (within 3 days of the previous one) followed by a magic byte.
class TlogReader {
 public:
  /// Throws skyweave::ConfigError if `path` cannot be opened.
  explicit TlogReader(const std::string& path);
  ~TlogReader();
  TlogReader(const TlogReader&) = delete;
  TlogReader& operator=(const TlogReader&) = delete;

  /// The next record, or nullopt at end of file.
  std::optional<TlogRecord> next();
  /// Bytes skipped while resynchronising.
  uint64_t bytes_skipped() const { return skipped_; }

 private:
  std::vector<uint8_t> data_;  // whole file: tlogs for tests/tools are small
  size_t pos_ = 0;
  uint64_t last_us_ = 0;
  bool have_last_ = false;
  uint64_t skipped_ = 0;
};

}  // namespace skyweave::mavlink
