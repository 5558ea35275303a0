# Interoperability tests: skyweave checked against node-mavlink (npm), an independent MAVLink implementation.
# scripts/install-test-deps installs node_modules here; `make test` runs it before ctest.
#   interop_build_*    (fixture setups) bring skyweave_mavlink_vectors and skyweave up to date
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
  "SKYWEAVE_BIN=${PROJECT_BINARY_DIR}/bin/skyweave"
  "SKYWEAVE_VECTORS=$<TARGET_FILE:skyweave_mavlink_vectors>")

# Build steps as fixtures: ctest does not build, and a stale or missing binary must not be tested.
add_test(NAME interop_build_vectors COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target skyweave_mavlink_vectors)
set_tests_properties(interop_build_vectors PROPERTIES FIXTURES_SETUP interop_vectors TIMEOUT 1200)
if(TARGET skyweave)
  add_test(NAME interop_build_skyweave COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target skyweave)
else()
  add_test(NAME interop_build_skyweave COMMAND ${CMAKE_COMMAND} -E echo
    "interop: the skyweave CLI target was not configured (the engine needs skyweave_autopilot); re-run cmake once it exists")
  set_tests_properties(interop_build_skyweave PROPERTIES WILL_FAIL TRUE)  # echo exits 0: invert, so the fixture fails
endif()
set_tests_properties(interop_build_skyweave PROPERTIES FIXTURES_SETUP interop_skyweave TIMEOUT 1200 RESOURCE_LOCK interop_build)
set_tests_properties(interop_build_vectors PROPERTIES RESOURCE_LOCK interop_build)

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
    LABELS interop)
  if(name STREQUAL "roundtrip")
    set_tests_properties(interop_${name} PROPERTIES FIXTURES_REQUIRED "interop_vectors;interop_node")
  else()
    set_tests_properties(interop_${name} PROPERTIES FIXTURES_REQUIRED "interop_skyweave;interop_node" RESOURCE_LOCK skyweave_live)
  endif()
endforeach()
