// tlog writer and reader. Timestamps are written big-endian exactly as given (skyweave passes sim-derived time).
#include "skyweave/mavlink/tlog.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "skyweave/core/assert.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/mavlink/frame.hpp"

namespace skyweave::mavlink {

namespace {
constexpr size_t kStampLen = 8;
constexpr uint64_t kPlausibleGapUs = 3ULL * 24 * 3600 * 1000000;  // pymavlink's resync rule: within 3 days

std::string open_error(const std::string& path) {
  return path + ": cannot open tlog: " + std::strerror(errno);
}

// Size of the frame starting at p (at least 3 bytes available), 0 if p is not a magic byte.
size_t frame_size_at(const uint8_t* p) {
  if (p[0] == kMagicV2) {
    const bool is_signed = (p[2] & kIncompatFlagSigned) != 0;
    return kHeaderLenV2 + p[1] + kChecksumLen + (is_signed ? kSignatureLen : 0);
  }
  if (p[0] == kMagicV1) return kHeaderLenV1 + p[1] + kChecksumLen;
  return 0;
}
}  // namespace

TlogWriter::TlogWriter(const std::string& path) : file_(std::fopen(path.c_str(), "wb")), path_(path) {
  if (file_ == nullptr) throw ConfigError(open_error(path));
}

TlogWriter::~TlogWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void TlogWriter::write(uint64_t unix_us, std::span<const uint8_t> frame) {
  SKYWEAVE_ASSERT(frame.size() <= kMaxFrameBytes, "TlogWriter::write: frame larger than a MAVLink frame");
  // one fwrite per record: timestamp big-endian, then the raw frame
  std::array<uint8_t, kStampLen + kMaxFrameBytes> rec;
  for (size_t i = 0; i < kStampLen; ++i) rec[i] = static_cast<uint8_t>(unix_us >> (56 - 8 * i));
  std::memcpy(rec.data() + kStampLen, frame.data(), frame.size());
  const size_t n = kStampLen + frame.size();
  // fwrite_unlocked (glibc, stdio(3)): a writer's file is used by one thread at a time (the engine's phases hand a
  // MAV to one worker), so the stdio lock fwrite takes per record is pure cost
  if (fwrite_unlocked(rec.data(), 1, n, file_) != n) throw std::runtime_error(path_ + ": tlog write failed");
}

void TlogWriter::flush() { std::fflush(file_); }

TlogReader::TlogReader(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw ConfigError(open_error(path));
  std::array<uint8_t, 65536> chunk;
  size_t n = 0;
  while ((n = std::fread(chunk.data(), 1, chunk.size(), f)) > 0) {
    data_.insert(data_.end(), chunk.begin(), chunk.begin() + static_cast<std::ptrdiff_t>(n));
  }
  std::fclose(f);
}

TlogReader::~TlogReader() = default;

std::optional<TlogRecord> TlogReader::next() {
  const size_t size = data_.size();
  while (pos_ + kStampLen + 3 <= size) {
    const uint8_t* p = data_.data() + pos_;
    uint64_t ts = 0;
    for (size_t i = 0; i < kStampLen; ++i) ts = (ts << 8) | p[i];
    const size_t frame_len = frame_size_at(p + kStampLen);
    const bool plausible = !have_last_ || (ts >= last_us_ ? ts - last_us_ : last_us_ - ts) <= kPlausibleGapUs;
    if (frame_len != 0 && plausible && pos_ + kStampLen + frame_len <= size) {
      TlogRecord rec;
      rec.unix_us = ts;
      rec.frame.assign(p + kStampLen, p + kStampLen + frame_len);
      pos_ += kStampLen + frame_len;
      last_us_ = ts;
      have_last_ = true;
      return rec;
    }
    // damaged: slide one byte and look for the next plausible record
    ++pos_;
    ++skipped_;
  }
  skipped_ += size - std::min(pos_, size);
  pos_ = size;
  return std::nullopt;
}

}  // namespace skyweave::mavlink
