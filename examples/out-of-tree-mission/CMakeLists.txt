# A mission written outside skyweave's source tree: built against an installed skyweave, loaded by `skyweave run`.
cmake_minimum_required(VERSION 3.25)
project(square_mission LANGUAGES CXX)

find_package(skyweave REQUIRED)  # -DCMAKE_PREFIX_PATH=<where skyweave is installed>

# libsquare_mission.so: a MODULE library linked against the skyweave program (its code comes from there at load time)
skyweave_add_mission_library(square_mission square_mission.cpp)
