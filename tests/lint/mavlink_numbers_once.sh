#!/usr/bin/env bash
# Fails if a MAVLink number (MAV_CMD, ArduCopter mode, MAV_RESULT, MAV_FRAME, type-mask bit) is defined outside
# the one place for it: include/skyweave/mavlink/enums.hpp (common.xml enums) and copter_mode.hpp (ArduCopter's
# COPTER_MODE). Everything else must name the typed enums, so two copies cannot drift apart.
# Usage: mavlink_numbers_once.sh SOURCE_ROOT
set -u
root=${1:?usage: $0 SOURCE_ROOT}
cd "$root" || exit 2
dirs=()
for d in src include apps; do [ -d "$d" ] && dirs+=("$d"); done
allowed='^include/skyweave/mavlink/(enums|copter_mode)\.hpp:'
found=0

report() {  # $1 = what, $2 = grep -n hits
  local hits
  hits=$(printf '%s' "$2" | grep -Ev "$allowed" || true)
  if [ -n "$hits" ]; then
    echo "MAVLink $1 defined outside include/skyweave/mavlink/{enums,copter_mode}.hpp:"
    echo "$hits"
    found=1
  fi
}

# named constants holding a command, mode, (mission) result, frame or type-mask number
names='(Nav|Do|Cmd|Mode|MavResult|MavCmd|Frame|Ignore|Condition|Request|Set|Get|MissionStart|ComponentArm|ArmDisarm|Takeoff|Land|Rtl|Loiter|Ack(Accepted|OperationCancelled)|Mission(Accepted|Unsupported|NoSpace|Invalid|Denied|Cancelled))'
src_grep() { grep -rnE --include='*.hpp' --include='*.cpp' --include='*.h' "$1" "${dirs[@]}"; }
report "number constants" "$(src_grep "constexpr [a-z0-9_:]+ k${names}[A-Za-z0-9]* = (0x[0-9A-Fa-f]+|[0-9]+)")"
# enum definitions that repeat the MAV_CMD or COPTER_MODE tables
report "enum tables" \
  "$(src_grep '\b(NavWaypoint|NavTakeoff|ComponentArmDisarm) = [0-9]+|\b(Stabilize = 0|Guided = 4|AltHold = 2)\b|\bInProgress = 5\b')"
# the navigation-command boundary (MAV_CMD_NAV_LAST = 95) belongs to mavlink::is_nav_command
report "MAV_CMD_NAV_LAST comparisons" "$(src_grep '(command|cmd|id|c)\)? *<=? *95\b')"
exit $found
