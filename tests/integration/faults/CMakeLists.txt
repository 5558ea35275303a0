# Faults during a run (issue 11, "Faults during a run"): each test flies a real scenario.
# Exit status 77 = skipped (ctest SKIP_RETURN_CODE).
# network: faults: a partition and a total-loss window in the leader-follower mission (~5 s)
add_test(NAME Integration.NetworkFaultsPartitionAndTotalLoss
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/network_faults_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
set_tests_properties(Integration.NetworkFaultsPartitionAndTotalLoss PROPERTIES LABELS integration TIMEOUT 120)
