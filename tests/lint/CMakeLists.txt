# Source checks that are not unit tests: a MAVLink number is defined once (include/skyweave/mavlink/).
add_test(NAME Lint.MavlinkNumbersDefinedOnce
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mavlink_numbers_once.sh ${PROJECT_SOURCE_DIR})
# The check itself must fail on a planted second definition (a tree with one copy of MAV_CMD_NAV_TAKEOFF).
add_test(NAME Lint.MavlinkNumbersDetectsRedefinition
         COMMAND ${CMAKE_COMMAND} -E env bash -c
                 "d=$(mktemp -d) && mkdir -p $d/src && echo 'constexpr uint16_t kNavTakeoff = 22;' > $d/src/x.cpp && ! ${CMAKE_CURRENT_SOURCE_DIR}/mavlink_numbers_once.sh $d; r=$?; rm -rf $d; exit $r")
set_tests_properties(Lint.MavlinkNumbersDefinedOnce Lint.MavlinkNumbersDetectsRedefinition PROPERTIES LABELS lint)
