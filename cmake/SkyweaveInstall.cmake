# cmake --install: the public headers, the component libraries, the skyweave program and a CMake package, so a
# mission author's own project does
#   find_package(skyweave REQUIRED)            # or COMPONENTS ns3, when skyweave was built with ns-3
#   skyweave_add_mission_library(my_missions my_mission.cpp)
# Exported targets (namespace skyweave::): skyweave (the program; plug-ins link it), headers, version, the
# components core mavlink mission planning autopilot net agent engine io analysis testing (MissionRun, the fixture for a
# mission author's unit tests: include/skyweave/testing/mission_test.hpp), and net_ns3 in component ns3.
include(CMakePackageConfigHelpers)

set(SKYWEAVE_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/skyweave)
set(SKYWEAVE_EXPORTED_COMPONENTS core mavlink mission planning autopilot net agent engine io analysis testing)

set(_skyweave_header_excludes)
if(NOT SKYWEAVE_HAVE_NS3)
  set(_skyweave_header_excludes PATTERN net_ns3 EXCLUDE)
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/skyweave DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp" ${_skyweave_header_excludes})
install(FILES ${PROJECT_BINARY_DIR}/include/skyweave/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/skyweave)

list(TRANSFORM SKYWEAVE_EXPORTED_COMPONENTS PREPEND skyweave_ OUTPUT_VARIABLE _skyweave_component_targets)
install(TARGETS skyweave skyweave_headers skyweave_version ${_skyweave_component_targets} EXPORT skyweaveTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT skyweaveTargets NAMESPACE skyweave:: DESTINATION ${SKYWEAVE_CMAKE_INSTALL_DIR})
if(SKYWEAVE_HAVE_NS3)
  install(TARGETS skyweave_net_ns3 EXPORT skyweaveNs3Targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT skyweaveNs3Targets NAMESPACE skyweave:: DESTINATION ${SKYWEAVE_CMAKE_INSTALL_DIR})
endif()

# What the config needs to find GeographicLib again (Debian ships no CMake config for it): the folders found here.
get_filename_component(SKYWEAVE_GEOGRAPHICLIB_LIBRARY_DIR ${GEOGRAPHICLIB_LIBRARY} DIRECTORY)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/skyweaveConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/skyweaveConfig.cmake INSTALL_DESTINATION ${SKYWEAVE_CMAKE_INSTALL_DIR})
# a plug-in runs only in the skyweave it was built against (include/skyweave/agent/plugin.hpp)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/skyweaveConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY ExactVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/skyweaveConfig.cmake ${PROJECT_BINARY_DIR}/cmake/skyweaveConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/FindAsio.cmake ${PROJECT_SOURCE_DIR}/cmake/SkyweaveMissionLibrary.cmake
        DESTINATION ${SKYWEAVE_CMAKE_INSTALL_DIR})
