#include "json_lines.hpp"

#include <gtest/gtest.h>

#include <string>

namespace skyweave::mission::detail {
namespace {

TEST(JsonLines, FindsLinesOfNestedValues) {
  const std::string text =
      "{\n"
      "  \"a\": \"x{[\\\"\",\n"
      "  \"mission\": {\n"
      "    \"items\": [\n"
      "      {\"params\": [1,\n"
      "                  2]},\n"
      "      {\n"
      "        \"command\": 16\n"
      "      }\n"
      "    ]\n"
      "  }\n"
      "}\n";
  const JsonLines lines(text);
  EXPECT_EQ(lines.line_of(""), 1);
  EXPECT_EQ(lines.line_of("/a"), 2);
  EXPECT_EQ(lines.line_of("/mission/items"), 4);
  EXPECT_EQ(lines.line_of("/mission/items/0/params/1"), 6);
  EXPECT_EQ(lines.line_of("/mission/items/1"), 7);
  EXPECT_EQ(lines.line_of("/mission/items/1/command"), 8);
  // unknown paths fall back to the nearest known ancestor
  EXPECT_EQ(lines.line_of("/mission/items/1/frame"), 7);
  EXPECT_EQ(lines.line_of("/nothing/here"), 1);
}

TEST(JsonLines, SkipsDeepNestingWithoutRecursion) {
  std::string text = "{\"deep\":";
  for (int i = 0; i < 100000; ++i) text += "[";
  for (int i = 0; i < 100000; ++i) text += "]";
  text += ",\n\"after\": 1}";
  const JsonLines lines(text, 4);
  EXPECT_EQ(lines.line_of("/after"), 2);
}

TEST(JsonLines, LineAtOffset) {
  EXPECT_EQ(line_at_offset("a\nb\nc", 0), 1);
  EXPECT_EQ(line_at_offset("a\nb\nc", 2), 2);
  EXPECT_EQ(line_at_offset("a\nb\nc", 4), 3);
  EXPECT_EQ(line_at_offset("a\nb\nc", 99), 3);
}

}  // namespace
}  // namespace skyweave::mission::detail
