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

# the leader-follower scenarios; the bridged one opens UDP sockets and runs paced to real time (about 40 s)
add_executable(skyweave_leader_follower_tests run_helpers.cpp leader_follower_test.cpp)
skyweave_target_defaults(skyweave_leader_follower_tests)
target_link_libraries(skyweave_leader_follower_tests PRIVATE skyweave::engine skyweave::io skyweave::analysis
  nlohmann_json::nlohmann_json GTest::gtest_main)
if(SKYWEAVE_HAVE_NS3)
  target_link_libraries(skyweave_leader_follower_tests PRIVATE skyweave::net_ns3)
endif()
gtest_discover_tests(skyweave_leader_follower_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "SKYWEAVE_SOURCE_DIR=${PROJECT_SOURCE_DIR}" TIMEOUT 300 LABELS integration)
