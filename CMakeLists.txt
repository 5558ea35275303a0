cmake_minimum_required(VERSION 3.25)
project(skyweave VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

set(SKYWEAVE_WITH_NS3 AUTO CACHE STRING "Build the optional ns-3 network backend (GPL-2.0-only ns-3): AUTO, ON or OFF")
set_property(CACHE SKYWEAVE_WITH_NS3 PROPERTY STRINGS AUTO ON OFF)
option(SKYWEAVE_BUILD_TESTS "Build unit, integration, CLI, golden and interop tests (needs GTest/GMock)" ON)
option(SKYWEAVE_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" ON)
option(SKYWEAVE_WERROR "Treat compiler warnings as errors (the Makefile and CI turn this on)" OFF)
option(SKYWEAVE_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs Clang; `make fuzz` sets this up)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(SkyweaveComponent)
include(SkyweaveMissionLibrary)  # skyweave_add_mission_library, also installed with the package

# What each dependency is for (and who uses it):
find_package(Eigen3 3.3 REQUIRED NO_MODULE)  # vectors and matrices (core, autopilot)
find_package(yaml-cpp REQUIRED)              # scenario files (engine)
find_package(nlohmann_json REQUIRED)         # QGC plans, summary.json, analysis (mission, engine, analysis, tests)
find_package(CLI11 REQUIRED)                 # the command line (apps/skyweave)
find_package(Threads REQUIRED)               # worker pool (engine), real-time pacing and GCS links (io)
find_package(Asio 1.12 REQUIRED)             # TCP/UDP ground-station links (io); header-only, cmake/FindAsio.cmake
# HTTP + WebSocket server of the live view (io/web_server.cpp), header-only over the same standalone asio
find_path(WEBSOCKETPP_INCLUDE_DIR websocketpp/server.hpp REQUIRED)
# GeographicLib: WGS84 <-> local NED (core). Debian ships no config package for it (only a FindGeographicLib.cmake
# outside CMake's module path), so it is found by header and library here.
find_path(GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/LocalCartesian.hpp REQUIRED)
find_library(GEOGRAPHICLIB_LIBRARY NAMES GeographicLib REQUIRED)
add_library(GeographicLib::GeographicLib UNKNOWN IMPORTED)
set_target_properties(GeographicLib::GeographicLib PROPERTIES
  IMPORTED_LOCATION ${GEOGRAPHICLIB_LIBRARY} INTERFACE_INCLUDE_DIRECTORIES ${GEOGRAPHICLIB_INCLUDE_DIR})

if(SKYWEAVE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(SKYWEAVE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# The version is defined once, in project(); programs include the generated skyweave/version.hpp.
configure_file(include/skyweave/version.hpp.in ${PROJECT_BINARY_DIR}/include/skyweave/version.hpp @ONLY)
add_library(skyweave_version INTERFACE)
add_library(skyweave::version ALIAS skyweave_version)
set_target_properties(skyweave_version PROPERTIES EXPORT_NAME version)
target_include_directories(skyweave_version INTERFACE $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
                                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# The public headers alone (include/skyweave/**, the version, Eigen, which they include): what a mission plug-in
# compiles against. Its code comes from the skyweave executable at load time (apps/skyweave/CMakeLists.txt).
add_library(skyweave_headers INTERFACE)
add_library(skyweave::headers ALIAS skyweave_headers)
set_target_properties(skyweave_headers PROPERTIES EXPORT_NAME headers)
target_include_directories(skyweave_headers INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(skyweave_headers INTERFACE skyweave::version Eigen3::Eigen)
target_compile_features(skyweave_headers INTERFACE cxx_std_20)

# ns-3 is optional: AUTO builds it when Debian's ns-3.37 is found.
set(SKYWEAVE_HAVE_NS3 OFF)
if(NOT SKYWEAVE_WITH_NS3 STREQUAL "OFF")
  find_package(ns3 3.37 QUIET)
  if(ns3_FOUND)
    set(SKYWEAVE_HAVE_NS3 ON)
  elseif(SKYWEAVE_WITH_NS3 STREQUAL "ON")
    message(FATAL_ERROR "SKYWEAVE_WITH_NS3=ON but ns-3 3.37 was not found (run scripts/install-deps)")
  endif()
endif()
message(STATUS "skyweave ${PROJECT_VERSION}: ns-3 backend ${SKYWEAVE_HAVE_NS3}, tests ${SKYWEAVE_BUILD_TESTS}, "
               "benchmarks ${SKYWEAVE_BUILD_BENCH}, warnings as errors ${SKYWEAVE_WERROR}")

add_subdirectory(src/core)
add_subdirectory(src/mavlink)
add_subdirectory(src/mission)
add_subdirectory(src/planning)
add_subdirectory(src/autopilot)
add_subdirectory(src/net)
if(SKYWEAVE_HAVE_NS3)
  add_subdirectory(src/net_ns3)
endif()
add_subdirectory(src/agent)
add_subdirectory(src/engine)
add_subdirectory(src/io)
add_subdirectory(src/companion)
add_subdirectory(src/analysis)
add_subdirectory(src/testing)
add_subdirectory(web/report)
add_subdirectory(apps/skyweave)
include(SkyweaveInstall)  # cmake --install: headers, libraries, the program and the skyweave CMake package
if(SKYWEAVE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(SKYWEAVE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SKYWEAVE_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
