#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "skyweave/mission/mission_files.hpp"
#include "test_support.hpp"

namespace skyweave::mission {
namespace {

using mavlink::to_wire;
using mavlink::MavCmd;
using mavlink::MavFrame;
using mavlink::MavMissionType;

using test::expect_config_error;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A minimal plan with the given item objects starting on line 8.
std::string plan_with_items(const std::string& items) {
  return "{\n"
         "  \"fileType\": \"Plan\",\n"
         "  \"version\": 1,\n"
         "  \"mission\": {\n"
         "    \"version\": 2,\n"
         "    \"plannedHomePosition\": [43.0, -78.0, 180],\n"
         "    \"items\": [\n" +
         items +
         "\n    ]\n"
         "  }\n"
         "}\n";
}

std::string simple_item(int command, int frame, const std::string& params, int jump_id) {
  return "{\"type\": \"SimpleItem\", \"command\": " + std::to_string(command) + ", \"frame\": " + std::to_string(frame) +
         ", \"autoContinue\": true, \"doJumpId\": " + std::to_string(jump_id) + ", \"params\": " + params + "}";
}

TEST(QgcPlan, ReadsRealisticSample) {
  const std::string path = test::source_path("src/mission/testdata/qgc_sample.plan");
  const MissionPlan plan = parse_qgc_plan(read_text(path), path);
  ASSERT_EQ(plan.items.size(), 9u);
  EXPECT_EQ(plan.items[0], make_home_item(-35.363261, 149.16523, 584.0));
  for (size_t i = 0; i < plan.items.size(); ++i) {
    EXPECT_EQ(plan.items[i].seq, i);
    EXPECT_EQ(plan.items[i].current, i == 0 ? 1 : 0);
    EXPECT_EQ(plan.items[i].autocontinue, 1);
    EXPECT_EQ(plan.items[i].mission_type, to_wire(MavMissionType::Mission));
  }
  const MissionItem& takeoff = plan.items[1];
  EXPECT_EQ(takeoff.command, to_wire(MavCmd::NavTakeoff));
  EXPECT_EQ(takeoff.frame, to_wire(MavFrame::GlobalRelativeAlt));
  EXPECT_TRUE(std::isnan(takeoff.param4));  // null in the file
  EXPECT_EQ(takeoff.x, -353632610);
  EXPECT_EQ(takeoff.y, 1491652300);
  EXPECT_FLOAT_EQ(takeoff.z, 20.0f);

  const MissionItem& speed = plan.items[2];
  EXPECT_EQ(speed.command, to_wire(MavCmd::DoChangeSpeed));
  EXPECT_EQ(speed.frame, to_wire(MavFrame::Mission));
  EXPECT_FLOAT_EQ(speed.param1, 1.0f);
  EXPECT_FLOAT_EQ(speed.param2, 8.0f);
  EXPECT_FLOAT_EQ(speed.param3, -1.0f);
  EXPECT_EQ(speed.x, 0);

  EXPECT_EQ(plan.items[3].x, -353623614);
  EXPECT_EQ(plan.items[3].y, 1491652311);
  EXPECT_FLOAT_EQ(plan.items[4].param1, 5.0f);  // hold 5 s
  EXPECT_EQ(plan.items[5].command, to_wire(MavCmd::NavLoiterTime));
  EXPECT_FLOAT_EQ(plan.items[5].param1, 10.0f);
  EXPECT_FLOAT_EQ(plan.items[5].param3, 1.0f);

  const MissionItem& jump = plan.items[6];
  EXPECT_EQ(jump.command, to_wire(MavCmd::DoJump));
  EXPECT_FLOAT_EQ(jump.param1, 3.0f);  // doJumpId 3 is seq 3
  EXPECT_FLOAT_EQ(jump.param2, 2.0f);

  EXPECT_EQ(plan.items[7].frame, to_wire(MavFrame::Global));  // AltitudeMode 3 (above terrain) is sent as AMSL
  EXPECT_FLOAT_EQ(plan.items[7].z, 614.25f);
  EXPECT_EQ(plan.items[8].command, to_wire(MavCmd::NavReturnToLaunch));

  ASSERT_EQ(plan.fence.circles.size(), 1u);
  EXPECT_EQ(plan.fence.circles[0], (FenceCircle{{-35.363261, 149.16523}, 300.0, true}));
  ASSERT_EQ(plan.fence.polygons.size(), 1u);
  EXPECT_FALSE(plan.fence.polygons[0].inclusion);
  ASSERT_EQ(plan.fence.polygons[0].vertices.size(), 4u);
  EXPECT_EQ(plan.fence.polygons[0].vertices[2], (LatLon{-35.3627, 149.1649}));
  EXPECT_FALSE(plan.fence.breach_return.has_value());
  ASSERT_EQ(plan.rally_points.size(), 2u);
  EXPECT_EQ(plan.rally_points[1], (RallyPoint{-35.3637, 149.1658, 40.0}));
  EXPECT_EQ(plan.qgc, QgcPlanSettings{});
}

TEST(QgcPlan, SampleRoundTrips) {
  const std::string path = test::source_path("src/mission/testdata/qgc_sample.plan");
  const MissionPlan plan = parse_qgc_plan(read_text(path), path);
  const std::string written = format_qgc_plan(plan);
  EXPECT_EQ(parse_qgc_plan(written, "written.plan"), plan);
  // and writing is stable
  EXPECT_EQ(format_qgc_plan(parse_qgc_plan(written, "written.plan")), written);
}

TEST(QgcPlan, ConstructedPlanRoundTrips) {
  MissionPlan plan;
  plan.items.push_back(make_home_item(43.000755, -78.776023, 180.0));
  plan.items.push_back(make_item(to_wire(MavCmd::NavTakeoff), to_wire(MavFrame::GlobalRelativeAlt), 43.000755, -78.776023, 10.0, {0, 0, 0, NAN}));
  plan.items.push_back(make_item(to_wire(MavCmd::NavWaypoint), 6 /* GLOBAL_RELATIVE_ALT_INT */, 43.0011151, -78.7755324, 12.5,
                                 {2.5f, 0.15f, 0, 90}));
  plan.items.push_back(make_item(to_wire(MavCmd::NavWaypoint), 10 /* TERRAIN_ALT */, -0.0000001, 179.9999999, 7.75));
  MissionItem no_xy = make_item(to_wire(MavCmd::NavLand), to_wire(MavFrame::GlobalRelativeAlt), NAN, NAN, 0.0);
  no_xy.autocontinue = 0;
  plan.items.push_back(no_xy);
  plan.items.push_back(make_item(to_wire(MavCmd::DoJump), to_wire(MavFrame::Mission), 0, 0, 0, {2, 3, 0, 0}));
  renumber(plan.items);
  plan.fence.circles.push_back(FenceCircle{{43.0, -78.77}, 120.5, false});
  plan.fence.polygons.push_back(FencePolygon{{{43.0, -78.0}, {43.1, -78.0}, {43.1, -78.1}}, true});
  plan.fence.breach_return = std::array<double, 3>{43.0005, -78.7765, 25.0};
  plan.rally_points.push_back(RallyPoint{43.0002, -78.7762, 30.0});
  plan.qgc.cruise_speed_m_s = 12.0;
  plan.qgc.hover_speed_m_s = 7.5;

  const std::string text = format_qgc_plan(plan);
  const MissionPlan back = parse_qgc_plan(text, "constructed.plan");
  EXPECT_EQ(back, plan);
}

TEST(QgcPlan, WritesQgcShapedItems) {
  MissionPlan plan;
  plan.items.push_back(make_home_item(43.0, -78.0, 180.0));
  plan.items.push_back(make_item(to_wire(MavCmd::NavTakeoff), to_wire(MavFrame::GlobalRelativeAlt), 43.0, -78.0, 10.0, {0, 0, 0, NAN}));
  plan.items.push_back(make_item(to_wire(MavCmd::DoChangeSpeed), to_wire(MavFrame::Mission), 0, 0, 0, {1, 0.15f, -1, 0}));
  renumber(plan.items);
  const auto j = nlohmann::json::parse(format_qgc_plan(plan));
  EXPECT_EQ(j["fileType"], "Plan");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["mission"]["version"], 2);
  EXPECT_EQ(j["mission"]["plannedHomePosition"], nlohmann::json::parse("[43.0, -78.0, 180.0]"));
  const auto& items = j["mission"]["items"];
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0]["type"], "SimpleItem");
  EXPECT_EQ(items[0]["doJumpId"], 1);
  EXPECT_TRUE(items[0]["params"][3].is_null());
  EXPECT_EQ(items[0]["AltitudeMode"], 1);
  EXPECT_EQ(items[0]["Altitude"], 10.0);
  EXPECT_TRUE(items[0]["AMSLAltAboveTerrain"].is_null());
  EXPECT_FALSE(items[1].contains("AltitudeMode"));  // not a positional frame
  EXPECT_EQ(items[1]["params"][1].get<double>(), 0.15);  // shortest float text, not 0.15000000596...
  EXPECT_EQ(j["geoFence"]["version"], 2);
  EXPECT_EQ(j["rallyPoints"]["version"], 2);
}

TEST(QgcPlan, MapsDoJumpIdsToSeq) {
  const std::string text = plan_with_items(simple_item(16, 3, "[0,0,0,0,43.0,-78.0,10]", 10) + ",\n" +
                                           simple_item(16, 3, "[0,0,0,0,43.001,-78.0,10]", 20) + ",\n" +
                                           simple_item(177, 2, "[20,4,0,0,0,0,0]", 30));
  const MissionPlan plan = parse_qgc_plan(text, "jump.plan");
  ASSERT_EQ(plan.items.size(), 4u);
  EXPECT_FLOAT_EQ(plan.items[3].param1, 2.0f);  // doJumpId 20 is the second item: seq 2
  EXPECT_FLOAT_EQ(plan.items[3].param2, 4.0f);

  const std::string bad = plan_with_items(simple_item(16, 3, "[0,0,0,0,43.0,-78.0,10]", 1) + ",\n" +
                                          simple_item(177, 2, "[7,1,0,0,0,0,0]", 2));
  expect_config_error([&] { parse_qgc_plan(bad, "jump.plan"); },
                      {"jump.plan:9:", "mission item 2", "DO_JUMP target doJumpId 7 matches no item"});
}

TEST(QgcPlan, ComplexItemIsRefusedByName) {
  const std::string survey =
      "      {\n"
      "        \"type\": \"ComplexItem\",\n"
      "        \"complexItemType\": \"survey\",\n"
      "        \"version\": 4\n"
      "      }";
  const std::string text = plan_with_items(simple_item(22, 3, "[0,0,0,null,43.0,-78.0,10]", 1) + ",\n" + survey);
  expect_config_error([&] { parse_qgc_plan(text, "survey.plan"); },
                      {"survey.plan:9:", "mission item 2 (mission.items[1])", "ComplexItem 'survey' is not supported"});
}

TEST(QgcPlan, MalformedFilesGiveClearErrors) {
  expect_config_error([] { parse_qgc_plan("{\n  \"fileType\": \"Plan\",\n  \"version\": 1,,\n}", "bad.plan"); },
                      {"bad.plan:3:", "invalid JSON"});
  expect_config_error([] { parse_qgc_plan("[1, 2]", "arr.plan"); }, {"arr.plan:1:", "must be a JSON object"});
  // a number beyond double range is nlohmann's out_of_range, not a parse error: still a ConfigError with the line
  expect_config_error([] { parse_qgc_plan("{\"fileType\": \"Plan\",\n \"version\": 1e999}", "big.plan"); },
                      {"big.plan:2:", "invalid JSON", "1e999"});
  expect_config_error([] { parse_qgc_plan("{\"fileType\": \"Mission\", \"version\": 1}", "x.plan"); },
                      {"x.plan:1:", "field 'fileType'", "expected \"Plan\""});
  expect_config_error([] { parse_qgc_plan("{\"fileType\": \"Plan\", \"version\": 2, \"mission\": {}}", "x.plan"); },
                      {"field 'version'", "version 2 not supported"});
  expect_config_error([] { parse_qgc_plan("{\"fileType\": \"Plan\", \"version\": 1}", "x.plan"); },
                      {"missing required key 'mission'"});
  expect_config_error(
      [] {
        parse_qgc_plan("{\"fileType\": \"Plan\", \"version\": 1,\n \"mission\": {\"version\": 2, \"items\": []}}",
                       "nohome.plan");
      },
      {"nohome.plan:2:", "field 'mission'", "missing required key 'plannedHomePosition'"});

  // item-level errors name the item, the field and its line
  expect_config_error([] { parse_qgc_plan(plan_with_items(simple_item(16, 3, "[0,0,0,0,43.0,-78.0]", 1)), "p.plan"); },
                      {"p.plan:8:", "mission item 1 (mission.items[0]), field 'params'", "7 values"});
  expect_config_error(
      [] { parse_qgc_plan(plan_with_items("{\"type\": \"SimpleItem\",\n \"command\": 16.5, \"frame\": 3, \"autoContinue\": true, "
                                          "\"params\": [0,0,0,0,0,0,0]}"),
                          "p.plan"); },
      {"p.plan:9:", "field 'mission.items[0].command'", "expected an integer"});
  expect_config_error(
      [] { parse_qgc_plan(plan_with_items(simple_item(16, 3, "[0,0,\"x\",0,43.0,-78.0,10]", 1)), "p.plan"); },
      {"field 'mission.items[0].params[2]'", "expected a number or null, got a string"});
  expect_config_error(
      [] { parse_qgc_plan(plan_with_items(simple_item(16, 3, "[0,0,0,0,95.0,-78.0,10]", 1)), "p.plan"); },
      {"field 'mission.items[0].params[4]'", "latitude 95.0 out of range"});
  // fuzz findings: a float field given a double beyond FLT_MAX turned into infinity and wrote back as null
  expect_config_error(
      [] { parse_qgc_plan(plan_with_items(simple_item(16, 3, "[0,0,0,0,45.0,-78.0,1e308]", 1)), "p.plan"); },
      {"field 'mission.items[0].params[6]'", "1e+308 does not fit a 32-bit float"});
  expect_config_error(
      [] {
        std::string text = plan_with_items(simple_item(16, 3, "[0,0,0,0,45.0,-78.0,10]", 1));
        text.replace(text.find("180]"), 4, "1e308]");
        parse_qgc_plan(text, "h.plan");
      },
      {"field 'mission.plannedHomePosition[2]'", "does not fit a 32-bit float"});
  expect_config_error(
      [] { parse_qgc_plan(plan_with_items(simple_item(16, 300, "[0,0,0,0,45.0,-78.0,10]", 1)), "p.plan"); },
      {"field 'mission.items[0].frame'", "out of range [0, 255]"});
  expect_config_error(
      [] {
        parse_qgc_plan(plan_with_items("{\"type\": \"SimpleItem\", \"command\": 16, \"frame\": 3, \"params\": [0,0,0,0,0,0,0]}"),
                       "p.plan");
      },
      {"mission item 1", "missing required key 'autoContinue'"});
  expect_config_error([] { parse_qgc_plan(plan_with_items("{\"type\": \"Waypoint\"}"), "p.plan"); },
                      {"mission item 1", "field 'type'", "unknown item type 'Waypoint'"});
  expect_config_error([] { parse_qgc_plan(plan_with_items("42"), "p.plan"); },
                      {"mission item 1", "expected an object, got a number"});

  const std::string bad_fence =
      "{\"fileType\": \"Plan\", \"version\": 1, \"mission\": {\"version\": 2, \"items\": [], "
      "\"plannedHomePosition\": [1, 2, 3]},\n \"geoFence\": {\"version\": 2, \"circles\": [{\"circle\": "
      "{\"center\": [1, 2], \"radius\": -5}}]}}";
  expect_config_error([&] { parse_qgc_plan(bad_fence, "f.plan"); },
                      {"f.plan:2:", "field 'geoFence.circles[0].circle.radius'", "must be positive"});
}

TEST(QgcPlan, ReadsVersion1FenceLayout) {
  const std::string text =
      "{\"fileType\": \"Plan\", \"version\": 1, \"mission\": {\"version\": 2, \"items\": [], "
      "\"plannedHomePosition\": [-34.9, 138.6, 10]}, \"geoFence\": {\"version\": 1, \"breachReturn\": [-34.92, 138.58],"
      "\"polygon\": [[-34.88, 138.48], [-34.87, 138.64], [-35.04, 138.68]]}}";
  const MissionPlan plan = parse_qgc_plan(text, "v1.plan");
  ASSERT_EQ(plan.fence.polygons.size(), 1u);
  EXPECT_TRUE(plan.fence.polygons[0].inclusion);
  EXPECT_EQ(plan.fence.polygons[0].vertices.size(), 3u);
  ASSERT_TRUE(plan.fence.breach_return.has_value());
  EXPECT_DOUBLE_EQ((*plan.fence.breach_return)[0], -34.92);
  EXPECT_EQ(plan.items.size(), 1u);  // home only
}

}  // namespace
}  // namespace skyweave::mission
