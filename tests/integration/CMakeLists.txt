add_executable(skyweave_integration_tests run_helpers.cpp three_mav_test.cpp fly_mission_test.cpp
  node_to_node_test.cpp determinism_test.cpp)
skyweave_target_defaults(skyweave_integration_tests)
target_link_libraries(skyweave_integration_tests PRIVATE skyweave::engine skyweave::analysis GTest::gtest_main)
if(SKYWEAVE_HAVE_NS3)
  target_link_libraries(skyweave_integration_tests PRIVATE skyweave::net_ns3)
  target_sources(skyweave_integration_tests PRIVATE end_to_end_test.cpp)  # needs routing
endif()
gtest_discover_tests(skyweave_integration_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "SKYWEAVE_SOURCE_DIR=${PROJECT_SOURCE_DIR}" TIMEOUT 600)
add_subdirectory(agent)  # `skyweave agent` script tests (tests/integration/agent/CMakeLists.txt)
