# Golden outputs: each case in cases.txt flies a short variant of a shipped scenario and compares every output
# file with the digests checked in under digests/ (scripts/golden --update regenerates them).
add_executable(skyweave_golden golden_digest.cpp)
skyweave_target_defaults(skyweave_golden)
target_link_libraries(skyweave_golden PRIVATE skyweave::mavlink nlohmann_json::nlohmann_json)

file(STRINGS cases.txt golden_lines REGEX "^[a-z]")
foreach(line IN LISTS golden_lines)
  string(REGEX MATCH "^([^ \t]+)[ \t]+([^ \t]+)" _ "${line}")
  set(case_name ${CMAKE_MATCH_1})
  set(case_needs ${CMAKE_MATCH_2})
  if(case_needs STREQUAL "ns3" AND NOT SKYWEAVE_HAVE_NS3)
    continue()
  endif()
  add_test(NAME Golden.${case_name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh $<TARGET_FILE:skyweave> $<TARGET_FILE:skyweave_golden>
                   ${PROJECT_SOURCE_DIR} ${case_name})
  set_tests_properties(Golden.${case_name} PROPERTIES LABELS golden TIMEOUT 300)
endforeach()
