# Interoperability tests: skyweave checked against node-mavlink (npm), an independent MAVLink implementation.
# scripts/install-test-deps installs node_modules here; `make test` runs it and builds every target before ctest
# (ctest itself never builds: run `cmake --build build` first).
#   interop_env        (fixture setup) fails loudly when node or node_modules/node-mavlink is missing
#   interop_roundtrip  every message type, encoded by one side and decoded by the other, both ways
#   interop_<live>     node --test scripts that run `skyweave run scenarios/gcs.yaml --speed 10` and act as a GCS

add_executable(skyweave_mavlink_vectors mavlink_vectors.cpp)
skyweave_target_defaults(skyweave_mavlink_vectors)
target_link_libraries(skyweave_mavlink_vectors PRIVATE skyweave::mavlink nlohmann_json::nlohmann_json)

find_program(SKYWEAVE_NODE node)
set(interop_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(interop_env
  "SKYWEAVE_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "SKYWEAVE_BIN=$<TARGET_FILE:skyweave>"
  "SKYWEAVE_VECTORS=$<TARGET_FILE:skyweave_mavlink_vectors>")

# Environment check as a fixture, so a missing node or npm install fails with a message instead of silently passing.
add_test(NAME interop_env COMMAND ${CMAKE_COMMAND}
  -DNODE=${SKYWEAVE_NODE} -DINTEROP_DIR=${interop_dir} -P ${interop_dir}/check_env.cmake)
set_tests_properties(interop_env PROPERTIES FIXTURES_SETUP interop_node TIMEOUT 60)

# Each live test starts its own skyweave (three MAVs at 10x real time); RESOURCE_LOCK keeps two of them from sharing
# the machine's two cores at once, which would slow simulated time and make wall-clock timeouts flaky.
set(interop_tests
  roundtrip:120
  connect:150
  commands:120
  clients:120
  tlog:120
  mission_flight:240
  signing:120)
foreach(entry IN LISTS interop_tests)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 timeout)
  if(SKYWEAVE_NODE)
    add_test(NAME interop_${name} COMMAND ${SKYWEAVE_NODE} --test ${interop_dir}/${name}.test.mjs WORKING_DIRECTORY ${interop_dir})
  else()
    # still registered (and failing) so the missing tool is reported, never skipped
    add_test(NAME interop_${name} COMMAND ${CMAKE_COMMAND} -E false)
  endif()
  set_tests_properties(interop_${name} PROPERTIES
    ENVIRONMENT "${interop_env}"
    TIMEOUT ${timeout}
    LABELS interop
    FIXTURES_REQUIRED interop_node)
  if(NOT name STREQUAL "roundtrip")  # roundtrip runs skyweave_mavlink_vectors, the others a live skyweave
    set_tests_properties(interop_${name} PROPERTIES RESOURCE_LOCK skyweave_live)
  endif()
endforeach()
