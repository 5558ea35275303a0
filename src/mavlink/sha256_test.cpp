// NIST FIPS 180-4 example vectors (csrc.nist.gov "SHA256.pdf", "SHA2_Additional") plus chunking checks.
#include "skyweave/mavlink/sha256.hpp"

#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "test_support.hpp"

namespace skyweave::mavlink {
namespace {

std::span<const uint8_t> as_bytes(std::string_view s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

std::string digest_hex(std::string_view s) {
  std::string h = test::hex(sha256(as_bytes(s)));
  std::erase(h, ' ');
  return h;
}

TEST(Sha256, NistVectors) {
  EXPECT_EQ(digest_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(digest_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(digest_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(digest_hex("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrs"
                       "mnopqrstnopqrstu"),
            "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
}

TEST(Sha256, MillionAs) {
  Sha256 s;
  const std::string block(1000, 'a');
  for (int i = 0; i < 1000; ++i) s.update(as_bytes(block));
  std::string h = test::hex(s.finish());
  std::erase(h, ' ');
  EXPECT_EQ(h, "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, ChunkingDoesNotMatter) {
  // lengths around the 55/56/64-byte padding boundaries, fed in uneven pieces
  for (size_t len : {55u, 56u, 57u, 63u, 64u, 65u, 119u, 120u, 200u}) {
    std::string msg;
    for (size_t i = 0; i < len; ++i) msg.push_back(static_cast<char>('a' + i % 26));
    const auto whole = sha256(as_bytes(msg));
    Sha256 s;
    size_t pos = 0, step = 1;
    while (pos < len) {
      const size_t n = std::min(step, len - pos);
      s.update(as_bytes(std::string_view(msg).substr(pos, n)));
      pos += n;
      step = step * 3 % 37 + 1;
    }
    EXPECT_EQ(s.finish(), whole) << "len " << len;
  }
}

}  // namespace
}  // namespace skyweave::mavlink
