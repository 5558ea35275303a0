#pragma once
// Mission files: QGroundControl's JSON .plan and the plain-text "QGC WPL 110" .waypoints (ArduPilot, Mission
// Planner, MAVProxy). Readers throw skyweave::ConfigError whose message starts "<source>:<line>: " and names the
// item and field at fault; `source` is the file name used in messages.
//
// .plan: mission.plannedHomePosition [lat, lon, AMSL alt] becomes item 0; each "SimpleItem" becomes one item
// (params[0..6] = param1..4, lat/x, lon/y, alt/z; null = NaN); DO_JUMP param1 is mapped from QGC's doJumpId
// to the target's seq; "ComplexItem"s (survey, corridor scan, structure scan) are refused by name. geoFence and
// rallyPoints are read and written back. Per-item Altitude/AltitudeMode/AMSLAltAboveTerrain are checked on read
// and regenerated from frame and z on write (the protocol item is authoritative).
// .waypoints: tab-separated "seq current frame command p1 p2 p3 p4 lat lon alt autocontinue", line 0 = home;
// fence and rally points have no place in it and are not written.
#include <string>
#include <string_view>

#include "skyweave/mission/mission_plan.hpp"

namespace skyweave::mission {

MissionPlan parse_qgc_plan(std::string_view text, const std::string& source);
std::string format_qgc_plan(const MissionPlan& plan);

MissionPlan parse_waypoints(std::string_view text, const std::string& source);
std::string format_waypoints(const MissionPlan& plan);

/// Picks the format from the content ("QGC WPL" header or a JSON object).
MissionPlan parse_mission_text(std::string_view text, const std::string& source);

/// Reads a .plan or .waypoints file (format from the content). ConfigError if unreadable or malformed.
MissionPlan read_mission_file(const std::string& path);
/// Writes the format named by the extension (.plan, .waypoints / .txt). ConfigError on other extensions or I/O failure.
void write_mission_file(const MissionPlan& plan, const std::string& path);

}  // namespace skyweave::mission
