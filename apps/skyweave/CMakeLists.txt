add_executable(skyweave main.cpp run_command.cpp list_command.cpp analyze_command.cpp agent_command.cpp registries.cpp mission_plugins.cpp
  stop_signals.cpp run_folder.cpp net_bridges.cpp bench_command.cpp bench_run.cpp sweep_command.cpp sweep_runner.cpp
  plan_command.cpp report_command.cpp)
add_executable(skyweave::skyweave ALIAS skyweave)
skyweave_target_defaults(skyweave)
# sweeps: the parts that only read and write files and text, apart, so they have unit tests of their own
add_library(skyweave_sweep STATIC sweep_plan.cpp sweep_files.cpp sweep_table.cpp sweep_emit.cpp)
skyweave_target_defaults(skyweave_sweep)
target_link_libraries(skyweave_sweep PUBLIC skyweave::core PRIVATE nlohmann_json::nlohmann_json)
if(SKYWEAVE_BUILD_TESTS)
  add_executable(skyweave_sweep_tests sweep_test.cpp)
  skyweave_target_defaults(skyweave_sweep_tests)
  target_link_libraries(skyweave_sweep_tests PRIVATE skyweave_sweep GTest::gtest_main)
  gtest_discover_tests(skyweave_sweep_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endif()

target_link_libraries(skyweave PRIVATE skyweave_sweep skyweave::engine skyweave::io skyweave::companion skyweave::analysis
  skyweave::planning skyweave_report_bundle yaml-cpp CLI11::CLI11 skyweave::version nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
if(SKYWEAVE_HAVE_NS3)
  target_link_libraries(skyweave PRIVATE skyweave::net_ns3)
endif()

# Mission plug-ins (include/skyweave/agent/plugin.hpp) are MODULE libraries linked against this executable, CMake's
# plugin-links-to-executable pattern: the executable exports its symbols (ENABLE_EXPORTS: -Wl,--export-dynamic) and
# the plug-in's undefined skyweave symbols resolve from it at dlopen, so one copy of skyweave's code and data runs.
# The objects of the components a mission uses are linked in whole, so every public function is there, not only
# those the built-in code happens to call (their archives, also on the link line through the engine, then add none).
set_target_properties(skyweave PROPERTIES ENABLE_EXPORTS ON EXPORT_NAME skyweave
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
foreach(component IN ITEMS core mavlink mission agent)
  target_sources(skyweave PRIVATE $<TARGET_OBJECTS:skyweave_${component}>)
endforeach()
# what a plug-in linking skyweave::skyweave compiles against: the headers only
target_link_libraries(skyweave INTERFACE skyweave::headers)
