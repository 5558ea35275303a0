add_executable(skyweave_integration_tests run_helpers.cpp three_mav_test.cpp fly_mission_test.cpp fidelity_test.cpp
  node_to_node_test.cpp determinism_test.cpp)
skyweave_target_defaults(skyweave_integration_tests)
target_link_libraries(skyweave_integration_tests PRIVATE skyweave::engine skyweave::analysis nlohmann_json::nlohmann_json
  GTest::gtest_main)
if(SKYWEAVE_HAVE_NS3)
  target_link_libraries(skyweave_integration_tests PRIVATE skyweave::net_ns3)
  target_sources(skyweave_integration_tests PRIVATE end_to_end_test.cpp)  # needs routing
endif()
gtest_discover_tests(skyweave_integration_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "SKYWEAVE_SOURCE_DIR=${PROJECT_SOURCE_DIR}" TIMEOUT 600)
# the coverage mission (issue 13): a 3 x 4 grid and the UB Stadium case with DLS and LKH-D (about 10 s together)
add_executable(skyweave_coverage_tests run_helpers.cpp coverage_test.cpp)
skyweave_target_defaults(skyweave_coverage_tests)
target_link_libraries(skyweave_coverage_tests PRIVATE skyweave::engine skyweave::analysis nlohmann_json::nlohmann_json
  GTest::gtest_main)
gtest_discover_tests(skyweave_coverage_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "SKYWEAVE_SOURCE_DIR=${PROJECT_SOURCE_DIR}" TIMEOUT 300 LABELS "integration;coverage")
add_subdirectory(agent)  # `skyweave agent` script tests (tests/integration/agent/CMakeLists.txt)
add_subdirectory(faults)  # faults during a run: hostile clients, vanishing ground stations, network faults, signals
# External flight controllers (issue 10): another skyweave process is MAV 2's flight controller over TCP, paced runs
add_test(NAME Integration.ExternalFcFliesThreeMavMission
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/external_fc_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
add_test(NAME Integration.ExternalFcLostLinkIsLoggedAndResumes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/external_fc_lost_link_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
add_test(NAME Integration.ExternalFcOverUdp
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/external_fc_udp_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
set_tests_properties(Integration.ExternalFcFliesThreeMavMission Integration.ExternalFcLostLinkIsLoggedAndResumes
                     Integration.ExternalFcOverUdp PROPERTIES LABELS integration TIMEOUT 180)
# `skyweave run` ended by SIGINT / SIGTERM / SIGHUP: exit 128 + signal, interrupted summary, whole CSV rows and tlogs
add_test(NAME Integration.RunSignalsLeaveWholeFiles
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_signals_test.sh $<TARGET_FILE:skyweave>
                 $<TARGET_FILE:skyweave_test_tlog_check> ${PROJECT_SOURCE_DIR})
set_tests_properties(Integration.RunSignalsLeaveWholeFiles PROPERTIES LABELS integration TIMEOUT 120)
# `skyweave run --threads 2`: same bytes as one thread; paced with a UDP ground-station link and ended by SIGINT
# (`make tsan` runs it under ThreadSanitizer)
add_test(NAME Integration.ThreadedRunMatchesOneThreadAndStopsOnSignal
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/threaded_run_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
set_tests_properties(Integration.ThreadedRunMatchesOneThreadAndStopsOnSignal PROPERTIES LABELS integration TIMEOUT 300)

# the leader-follower scenarios; the bridged one opens UDP sockets and runs paced to real time (about 40 s)
add_executable(skyweave_leader_follower_tests run_helpers.cpp leader_follower_test.cpp)
skyweave_target_defaults(skyweave_leader_follower_tests)
target_link_libraries(skyweave_leader_follower_tests PRIVATE skyweave::engine skyweave::io skyweave::analysis asio::asio
  nlohmann_json::nlohmann_json GTest::gtest_main)
if(SKYWEAVE_HAVE_NS3)
  target_link_libraries(skyweave_leader_follower_tests PRIVATE skyweave::net_ns3)
endif()
gtest_discover_tests(skyweave_leader_follower_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "SKYWEAVE_SOURCE_DIR=${PROJECT_SOURCE_DIR}" TIMEOUT 300 LABELS integration)

# A mission (a plug-in) that throws mid-flight: only its MAV fails, its flight controller's lost-companion failsafe
# lands or returns it, the others fly on unchanged, exit status 3
skyweave_add_mission_library(skyweave_test_hover_then_throw hover_then_throw_plugin.cpp)
target_compile_options(skyweave_test_hover_then_throw PRIVATE ${SKYWEAVE_WARNINGS})
add_test(NAME Integration.MissionThatThrowsFailsOnlyItsMav
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mission_throws_test.sh $<TARGET_FILE:skyweave>
                 $<TARGET_FILE:skyweave_test_hover_then_throw> ${PROJECT_SOURCE_DIR})
set_tests_properties(Integration.MissionThatThrowsFailsOnlyItsMav PROPERTIES LABELS integration TIMEOUT 120)
# `skyweave sweep` (issue 12, item 4): locally and through GNU parallel (~7 s), and as a Slurm job array on a
# single-node Slurm the test starts itself (~16 s; skipped, exit 77, where Slurm or munge cannot run)
add_test(NAME Integration.SweepLocallyAndThroughGnuParallel
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
add_test(NAME Integration.SweepThroughSlurm
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_slurm_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
set_tests_properties(Integration.SweepLocallyAndThroughGnuParallel Integration.SweepThroughSlurm
                     PROPERTIES LABELS integration TIMEOUT 240 SKIP_RETURN_CODE 77)
# more than 255 MAVs (issue 12, item 3): 300 MAVs fly to the end, outputs use the wide ids (~5 s)
add_test(NAME Integration.ThreeHundredMavsWithIdsAbove255Land
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/wide_ids_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
set_tests_properties(Integration.ThreeHundredMavsWithIdsAbove255Land PROPERTIES LABELS integration TIMEOUT 180)
# skyweave report on a three-MAV and a node-to-node run: the page's data against the run's files; bad run folders exit 2
add_test(NAME Integration.ReportHoldsTheRunsDataAndRefusesBadFolders
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR} ${SKYWEAVE_HAVE_REPORT})
set_tests_properties(Integration.ReportHoldsTheRunsDataAndRefusesBadFolders PROPERTIES LABELS "integration;report" TIMEOUT 180)
# scripts/fidelity --check (issue 15): flies the single-MAV mission and both node-to-node variants, measures them with
# `skyweave analyze flight` / `analyze link --fidelity`, exit 1 when a flight figure leaves its SITL tolerance (~25 s)
add_test(NAME Integration.FidelityScriptChecksEverySegment COMMAND ${PROJECT_SOURCE_DIR}/scripts/fidelity --check)
set_tests_properties(Integration.FidelityScriptChecksEverySegment PROPERTIES LABELS integration TIMEOUT 300
  ENVIRONMENT "SKYWEAVE_BIN=$<TARGET_FILE:skyweave>;OUT=${CMAKE_CURRENT_BINARY_DIR}/fidelity-out")
