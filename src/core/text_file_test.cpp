#include "skyweave/core/text_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "skyweave/core/settings.hpp"

namespace skyweave {
namespace {

std::string error_of(const std::string& path, size_t max_bytes = kMaxInputFileBytes) {
  try {
    read_text_file(path, "scenario file", max_bytes);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(TextFile, ReadsAWholeFile) {
  const std::string path = ::testing::TempDir() + "/skyweave_text_file.txt";
  std::ofstream(path, std::ios::binary) << std::string(100000, 'x') << "end";
  EXPECT_EQ(read_text_file(path, "scenario file").size(), 100003u);
  EXPECT_NE(error_of(path, 1000).find("is larger than"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(TextFile, EndlessDevicesDirectoriesAndMissingFilesAreConfigErrors) {
  EXPECT_EQ(error_of("/dev/zero").rfind("/dev/zero: scenario file is larger than 16 MiB", 0), 0u) << error_of("/dev/zero");
  EXPECT_EQ(error_of("/").rfind("/: cannot read scenario file: it is a directory", 0), 0u) << error_of("/");
  EXPECT_EQ(error_of("/no/such/file").rfind("/no/such/file: cannot open scenario file: No such file", 0), 0u);
}

TEST(TextFile, FindsTheFirstByteThatIsNotUtf8) {
  EXPECT_EQ(find_invalid_utf8("plain ascii"), std::string_view::npos);
  EXPECT_EQ(find_invalid_utf8("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x9A\x81"), std::string_view::npos);  // é € 🚁
  EXPECT_EQ(find_invalid_utf8("ab\xFF"), 2u);
  EXPECT_EQ(find_invalid_utf8("a\xC3"), 1u);               // truncated
  EXPECT_EQ(find_invalid_utf8("\xC0\xAF"), 0u);            // overlong '/'
  EXPECT_EQ(find_invalid_utf8("\xED\xA0\x80"), 0u);        // a UTF-16 surrogate
  EXPECT_EQ(find_invalid_utf8("\xF4\x90\x80\x80"), 0u);    // above U+10FFFF
  EXPECT_EQ(find_invalid_utf8("x\x80y"), 1u);              // a lone continuation byte
}

}  // namespace
}  // namespace skyweave
