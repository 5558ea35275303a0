# Faults during a run (issue 11, "Faults during a run"): each test flies a real scenario.
# Exit status 77 = skipped (ctest SKIP_RETURN_CODE).
# network: faults: a partition and a total-loss window in the leader-follower mission (~5 s)
add_test(NAME Integration.NetworkFaultsPartitionAndTotalLoss
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/network_faults_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
set_tests_properties(Integration.NetworkFaultsPartitionAndTotalLoss PROPERTIES LABELS integration TIMEOUT 120)
# garbage, floods, never-reading clients and connection storms on every listening port while a mission flies:
# outputs byte-identical to the undisturbed run (two paced runs at 4x, ~25 s)
add_test(NAME Integration.HostileClientsOnEveryPortLeaveOutputsIdentical
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hostile_ports_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
# the issue's acceptance test: a never-reading client on MAV 1, floods beside it; other links keep their rates,
# outputs unchanged, SIGINT ends the run within 2 s (paced to real time, ~35 s)
add_test(NAME Integration.NeverReadingClientStallsNothing
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/never_reading_client_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
set_tests_properties(Integration.HostileClientsOnEveryPortLeaveOutputsIdentical Integration.NeverReadingClientStallsNothing
                     PROPERTIES LABELS integration TIMEOUT 180)
# ground stations killed (kill -9) or closing mid-flight and reconnecting; FS_GCS_ENABLE 1 -> RTL after FS_GCS_TIMEOUT
# as in ArduCopter, 0 -> flies on (paced at 2x, ~30 s)
add_test(NAME Integration.GroundStationsVanishAndReconnect
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gcs_reconnect_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
set_tests_properties(Integration.GroundStationsVanishAndReconnect PROPERTIES LABELS integration TIMEOUT 180)
# every shipped scenario interrupted by SIGINT, SIGTERM and SIGHUP: every file parses completely (~90 s for the
# scenarios without ns-3; the ns-3 ones are skipped, exit 77, when skyweave has no ns-3 backend)
foreach(kind plain ns3)
  add_test(NAME Integration.InterruptedScenariosLeaveWholeFiles.${kind}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupted_scenarios_test.sh $<TARGET_FILE:skyweave>
                   $<TARGET_FILE:skyweave_test_tlog_check> ${PROJECT_SOURCE_DIR} ${kind})
  set_tests_properties(Integration.InterruptedScenariosLeaveWholeFiles.${kind} PROPERTIES LABELS integration
                       SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()
# garbage and an endless flood on a `skyweave agent`'s NCU port while it flies: the same mission events as an
# undisturbed agent beside it (paced, ~20 s)
add_test(NAME Integration.HostileClientsOnAnAgentsPort
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/agent_hostile_ports_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
set_tests_properties(Integration.HostileClientsOnAnAgentsPort PROPERTIES LABELS integration TIMEOUT 180)
