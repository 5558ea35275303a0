#include "skyweave/core/suggest.hpp"

#include <gtest/gtest.h>

namespace skyweave {
namespace {

TEST(Suggest, EditDistance) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("WPNAV_SPEED", "wpnav_speed"), 0u);  // case does not count
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("stosp", "stops"), 1u);  // two neighbours swapped: one edit
  EXPECT_EQ(edit_distance("ca", "abc"), 3u);       // optimal string alignment: no edit of a swapped pair
}

TEST(Suggest, NamesTheClosestCandidates) {
  const std::vector<std::string_view> params{"WPNAV_SPEED", "WPNAV_SPEED_UP", "WPNAV_SPEED_DN", "RTL_ALT", "LAND_SPEED"};
  EXPECT_EQ(did_you_mean("WPNAV_SPED", params), " (did you mean WPNAV_SPEED?)");
  EXPECT_EQ(did_you_mean("WPNAV_SPEED_U", params), " (did you mean WPNAV_SPEED_UP, WPNAV_SPEED or WPNAV_SPEED_DN?)");
  EXPECT_EQ(did_you_mean("GPS_TYPE", params), "");
  EXPECT_EQ(did_you_mean("RTL_AL", params), " (did you mean RTL_ALT?)");
}

}  // namespace
}  // namespace skyweave
