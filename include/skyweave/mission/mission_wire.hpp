#pragma once
// A mission::MissionItem to and from its MAVLink messages (MISSION_ITEM_INT, legacy float MISSION_ITEM): the one
// place the field-by-field copy is written, for the mission client and its tests.
#include "skyweave/mavlink/messages.hpp"
#include "skyweave/mission/mission_plan.hpp"

namespace skyweave::mission {

namespace detail {
/// The fields MISSION_ITEM_INT and MISSION_ITEM share (all but x/y, whose encodings differ).
template <class Msg>
MissionItem common_fields(const Msg& m) {
  MissionItem it;
  it.seq = m.seq;
  it.frame = m.frame;
  it.command = m.command;
  it.current = m.current;
  it.autocontinue = m.autocontinue;
  it.param1 = m.param1;
  it.param2 = m.param2;
  it.param3 = m.param3;
  it.param4 = m.param4;
  it.z = m.z;
  it.mission_type = m.mission_type;
  return it;
}
}  // namespace detail

/// The item a MISSION_ITEM_INT carries (x/y already scaled integers, as on the wire).
inline MissionItem from_wire(const mavlink::MissionItemInt& m) {
  MissionItem it = detail::common_fields(m);
  it.x = m.x;
  it.y = m.y;
  return it;
}

/// The item a legacy float MISSION_ITEM carries: x/y in degrees or metres, scaled by the item's frame and command;
/// a value that does not fit MISSION_ITEM_INT becomes 0.
inline MissionItem from_wire(const mavlink::MissionItem& m) {
  MissionItem it = detail::common_fields(m);
  if (!it.set_param5(m.x)) it.x = 0;
  if (!it.set_param6(m.y)) it.y = 0;
  return it;
}

/// Copies `it` into a MISSION_ITEM_INT; addressing, seq and mission_type stay the caller's.
inline void fill_wire(const MissionItem& it, mavlink::MissionItemInt& m) {
  m.frame = it.frame;
  m.command = it.command;
  m.current = it.current;
  m.autocontinue = it.autocontinue;
  m.param1 = it.param1;
  m.param2 = it.param2;
  m.param3 = it.param3;
  m.param4 = it.param4;
  m.x = it.x;
  m.y = it.y;
  m.z = it.z;
}

}  // namespace skyweave::mission
