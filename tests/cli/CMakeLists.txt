# Exit statuses and messages of the skyweave command line for bad input.
add_test(NAME Cli.BadInputExitsTwoWithFileLineAndField
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
# README's "Built-in missions" parameter tables are generated from the missions' declarations.
add_test(NAME Cli.ReadmeMissionTablesMatchList
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/readme_missions_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
# Hostile input (seeds that wrap, alias bombs, endless files, bytes that are not UTF-8, ...): exit 2, no run folder.
add_test(NAME Cli.HostileInputIsRefusedWithExitTwo
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hostile_input_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
# External flight controllers: bad endpoints and unpaced runs refused (exit 2, no run folder), implied real-time pacing.
add_test(NAME Cli.ExternalFcRefusalsAndPacing
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/external_fc_cli_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
# an external agent (examples/external-agent/ncu_agent.py, python3) in a paced run through a MAV's ncu_port (~20 s)
add_test(NAME Cli.ExternalAgentTakesPartThroughNcuPort
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/external_agent_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
set_tests_properties(Cli.ExternalAgentTakesPartThroughNcuPort PROPERTIES LABELS integration TIMEOUT 120)
# network bridges (net: {bridge: ...}): pacing rule and socket errors
add_test(NAME Cli.BridgedRunsNeedPacingAndNameBadBridges
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bridge_cli_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
# skyweave bench in its short mode (tiny swarms, 20 s runs): table shape, positive and consistent figures, bench.csv,
# instruction counts when valgrind is installed, bad options exit 2
add_test(NAME Cli.BenchPrintsConsistentTable
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench_cli_test.py $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
# label bench: it runs valgrind (cachegrind) on the program, which a sanitizer build cannot run under
set_tests_properties(Cli.BenchPrintsConsistentTable PROPERTIES TIMEOUT 300 LABELS bench)
# no network input makes a run write outside its run folder (strace of a paced run under a hostile client, ~5 s)
add_test(NAME Cli.NetworkInputWritesOnlyIntoTheRunFolder
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/writes_only_run_folder_test.sh $<TARGET_FILE:skyweave>)
set_tests_properties(Cli.NetworkInputWritesOnlyIntoTheRunFolder PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
# skyweave plan coverage: files per drone, the stadium ordering, determinism, bad input (exit 2, nothing written)
add_test(NAME Cli.PlanCoverageWritesMissionsAndRefusesBadInput
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plan_cli_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR})
set_tests_properties(Cli.PlanCoverageWritesMissionsAndRefusesBadInput PROPERTIES TIMEOUT 300)
