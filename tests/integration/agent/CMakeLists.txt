# `skyweave agent` flown against real sockets: script tests that start a paced `skyweave run` as the flight
# controllers and agents beside it. Exit status 77 = skipped (ctest SKIP_RETURN_CODE).
add_executable(skyweave_test_tcp_proxy tcp_proxy.cpp)
skyweave_target_defaults(skyweave_test_tcp_proxy)
target_link_libraries(skyweave_test_tcp_proxy PRIVATE asio::asio)
add_executable(skyweave_test_tlog_check tlog_check.cpp)
skyweave_target_defaults(skyweave_test_tlog_check)
target_link_libraries(skyweave_test_tlog_check PRIVATE skyweave::mavlink skyweave::core)

# two network namespaces joined by a veth pair, an agent in each (needs root and `ip netns`; skipped otherwise)
add_test(NAME Integration.AgentTwoMavOverVeth
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/agent_netns_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
# the flight-controller link cut mid-flight and restored (a proxy between agent and flight controller)
add_test(NAME Integration.AgentFcLinkLossAndReconnect
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/agent_fc_link_test.sh $<TARGET_FILE:skyweave>
                 $<TARGET_FILE:skyweave_test_tcp_proxy> ${PROJECT_SOURCE_DIR})
# SIGINT / SIGTERM / SIGHUP: whole logs, summary.json interrupted, exit 128 + signal
add_test(NAME Integration.AgentSignals
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/agent_signals_test.sh $<TARGET_FILE:skyweave>
                 $<TARGET_FILE:skyweave_test_tlog_check> ${PROJECT_SOURCE_DIR})
# MAVLink 2 signing between the agent and a flight controller that requires it
add_test(NAME Integration.AgentSigningWithTheFlightController
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/agent_signing_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
set_tests_properties(Integration.AgentTwoMavOverVeth Integration.AgentFcLinkLossAndReconnect Integration.AgentSignals
  Integration.AgentSigningWithTheFlightController
  PROPERTIES LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 240)
# bad command lines: exit 2 naming the option, no log folder
add_test(NAME Cli.AgentBadInputExitsTwo COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/agent_cli_test.sh $<TARGET_FILE:skyweave>)
