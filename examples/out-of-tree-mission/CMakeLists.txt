# A mission written outside skyweave's source tree: built against an installed skyweave, loaded by `skyweave run`.
cmake_minimum_required(VERSION 3.25)
project(square_mission LANGUAGES CXX)

find_package(skyweave REQUIRED)  # -DCMAKE_PREFIX_PATH=<where skyweave is installed>

# libsquare_mission.so: a MODULE library linked against the skyweave program (its code comes from there at load time)
skyweave_add_mission_library(square_mission square_mission.cpp)

# A unit test of the mission with skyweave::testing, when GoogleTest is installed (`ctest --test-dir build`)
find_package(GTest QUIET)
if(GTest_FOUND)
  enable_testing()
  add_executable(square_mission_test square_mission_test.cpp square_mission.cpp)
  target_link_libraries(square_mission_test PRIVATE skyweave::testing GTest::gtest_main)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(square_mission_test PRIVATE -ffp-contract=off)  # as skyweave_add_mission_library does
  endif()
  add_test(NAME SquareMission COMMAND square_mission_test)
endif()
