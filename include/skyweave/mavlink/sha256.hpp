#pragma once
// SHA-256 (FIPS 180-4) for MAVLink 2 signing. Written here rather than taken from OpenSSL (Apache-2.0, which may not
// share a binary with the GPL-2.0-only ns-3 backend) or nettle (LGPL, an extra system dependency) — it is ~100 lines
// and is checked against the NIST example vectors in sha256_test.cpp. Not constant-time; fine for a simulator.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace skyweave::mavlink {

class Sha256 {
 public:
  using Digest = std::array<uint8_t, 32>;
  Sha256();
  void update(std::span<const uint8_t> data);
  /// Pads and returns the digest; the object must not be updated afterwards.
  Digest finish();

 private:
  void compress(const uint8_t* block);
  std::array<uint32_t, 8> h_;
  std::array<uint8_t, 64> block_{};
  size_t block_len_ = 0;
  uint64_t total_len_ = 0;  // bytes
};

/// One-shot digest.
[[nodiscard]] Sha256::Digest sha256(std::span<const uint8_t> data);

}  // namespace skyweave::mavlink
