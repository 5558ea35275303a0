// libFuzzer target: the MAVLink stream parser fed arbitrary bytes in arbitrary chunks. Every frame it delivers must
// parse again, alone, to the same bytes, and its counters must account for every byte.
#include <cstdint>
#include <cstdlib>
#include <span>
#include <vector>

#include "skyweave/mavlink/parser.hpp"

using skyweave::mavlink::Frame;
using skyweave::mavlink::Parser;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const size_t chunk = 1 + data[0] % 64;  // the first byte picks the read size, as a socket would split the stream
  const std::span<const uint8_t> in(data + 1, size - 1);
  Parser parser;
  std::vector<std::vector<uint8_t>> frames;
  for (size_t pos = 0; pos < in.size(); pos += chunk) {
    parser.feed(in.subspan(pos, std::min(chunk, in.size() - pos)), [&](const Frame& f) {
      const auto b = f.bytes();
      frames.emplace_back(b.begin(), b.end());
    });
  }
  size_t delivered_bytes = 0;
  for (const auto& bytes : frames) {
    delivered_bytes += bytes.size();
    Parser again;
    size_t n = 0;
    again.feed(bytes, [&](const Frame& f) {
      ++n;
      if (!std::equal(f.bytes().begin(), f.bytes().end(), bytes.begin(), bytes.end())) std::abort();
    });
    if (n != 1) std::abort();
  }
  const auto& st = parser.stats();
  if (st.frames_ok != frames.size()) std::abort();
  if (delivered_bytes + st.bytes_dropped + parser.buffered() != in.size()) std::abort();
  return 0;
}
