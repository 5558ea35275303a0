add_executable(skyweave main.cpp run_command.cpp list_command.cpp analyze_command.cpp agent_command.cpp registries.cpp mission_plugins.cpp
  stop_signals.cpp run_folder.cpp net_bridges.cpp bench_command.cpp bench_run.cpp sweep_command.cpp sweep_runner.cpp
  plan_command.cpp report_command.cpp view_command.cpp)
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

# The web view's page (web/view, README "Watching a run"): its npm packages are installed from the lock file into the
# build folder (npm ci), esbuild bundles it into one HTML file, and the binary embeds that as view_page.cpp, so
# `skyweave run --view` and `skyweave view` serve it with no file beside them and fetch nothing at run time.
find_program(SKYWEAVE_NODE node)
find_program(SKYWEAVE_NPM npm)
if(SKYWEAVE_NODE AND SKYWEAVE_NPM)
  set(view_default ON)
else()
  set(view_default OFF)
endif()
option(SKYWEAVE_WITH_VIEW "Bundle and embed the web view (web/view; needs Node.js and npm at build time)" ${view_default})
set(SKYWEAVE_VIEW_DIR ${PROJECT_BINARY_DIR}/web/view CACHE INTERNAL "where the view's npm packages and bundle go")
if(SKYWEAVE_WITH_VIEW)
  if(NOT SKYWEAVE_NODE OR NOT SKYWEAVE_NPM)
    message(FATAL_ERROR "SKYWEAVE_WITH_VIEW=ON needs node and npm (scripts/install-deps installs them)")
  endif()
  set(view_src ${PROJECT_SOURCE_DIR}/web/view)
  file(GLOB view_sources CONFIGURE_DEPENDS ${view_src}/src/*)
  configure_file(${view_src}/package.json ${SKYWEAVE_VIEW_DIR}/package.json COPYONLY)
  configure_file(${view_src}/package-lock.json ${SKYWEAVE_VIEW_DIR}/package-lock.json COPYONLY)
  configure_file(${view_src}/build.mjs ${SKYWEAVE_VIEW_DIR}/build.mjs COPYONLY)
  add_custom_command(OUTPUT ${SKYWEAVE_VIEW_DIR}/node_modules/.package-lock.json
    COMMAND ${SKYWEAVE_NPM} ci --no-audit --no-fund --loglevel=error
    WORKING_DIRECTORY ${SKYWEAVE_VIEW_DIR}
    DEPENDS ${view_src}/package.json ${view_src}/package-lock.json
    COMMENT "npm ci: the web view's packages (esbuild, playwright-core) from web/view/package-lock.json")
  add_custom_command(OUTPUT ${SKYWEAVE_VIEW_DIR}/view_page.cpp ${SKYWEAVE_VIEW_DIR}/view.html
    COMMAND ${SKYWEAVE_NODE} ${SKYWEAVE_VIEW_DIR}/build.mjs ${view_src} ${SKYWEAVE_VIEW_DIR}
    DEPENDS ${view_sources} ${view_src}/build.mjs ${SKYWEAVE_VIEW_DIR}/node_modules/.package-lock.json
    COMMENT "esbuild: bundling the web view into view_page.cpp")
  target_sources(skyweave PRIVATE ${SKYWEAVE_VIEW_DIR}/view_page.cpp)
else()
  target_sources(skyweave PRIVATE view_page_none.cpp)
endif()
message(STATUS "skyweave: web view ${SKYWEAVE_WITH_VIEW}")
