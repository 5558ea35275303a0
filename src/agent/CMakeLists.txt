if(NOT TARGET skyweave_mavlink)
  message(STATUS "skyweave: agent skipped until mavlink exists")
  return()
endif()
skyweave_add_component(agent
  SOURCES mcu.cpp mission_registry.cpp missions/builtin_missions.cpp missions/mission_steps.cpp
          missions/takeoff_loiter_land.cpp missions/link_probe.cpp missions/relay_circle.cpp
  PUBLIC_DEPS skyweave::core skyweave::mavlink
  TESTS mcu_test.cpp)
