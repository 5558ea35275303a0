# libFuzzer targets (https://llvm.org/docs/LibFuzzer.html), one per input surface. `make fuzz` configures a build
# directory of their own with Clang and CMAKE_CXX_FLAGS="-fsanitize=address,undefined,fuzzer-no-link", so the
# libraries they exercise are instrumented too, then runs each (scripts/fuzz).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SKYWEAVE_BUILD_FUZZERS needs Clang for libFuzzer (configure with CXX=clang++-14; see make fuzz)")
endif()

add_custom_target(skyweave_fuzzers)
function(skyweave_add_fuzzer name)
  add_executable(skyweave_fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(skyweave_fuzz_${name} PRIVATE ${ARGN})
  target_link_options(skyweave_fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(skyweave_fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  add_dependencies(skyweave_fuzzers skyweave_fuzz_${name})
endfunction()

skyweave_add_fuzzer(mavlink_parser skyweave::mavlink)
skyweave_add_fuzzer(mcu skyweave::agent)
skyweave_add_fuzzer(copter skyweave::autopilot)
skyweave_add_fuzzer(scenario skyweave::engine)
skyweave_add_fuzzer(mission_file skyweave::mission)
skyweave_add_fuzzer(parm_file skyweave::engine)
skyweave_add_fuzzer(ncu_wire skyweave::io)
