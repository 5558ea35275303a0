# skyweave_add_mission_library(NAME SOURCES...): a mission plug-in (include/skyweave/agent/plugin.hpp), built as
# a MODULE library lib<NAME>.so that `skyweave run` loads (`missions: [lib<NAME>.so]` or `--missions lib<NAME>.so`).
# It links the skyweave executable target, CMake's plugin-links-to-executable pattern: it compiles against the
# public headers and its skyweave symbols resolve from the running skyweave program, never from a second copy.
function(skyweave_add_mission_library name)
  if(NOT ARGN)
    message(FATAL_ERROR "skyweave_add_mission_library(${name}): no source files")
  endif()
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE skyweave::skyweave)
  target_compile_features(${name} PRIVATE cxx_std_20)
  set_target_properties(${name} PROPERTIES CXX_EXTENSIONS OFF PREFIX "lib")
  # skyweave's own floating-point rule: no fused multiply-add contraction, so a mission computes the same numbers
  # whatever -march its author builds with (runs stay deterministic across machines)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${name} PRIVATE -ffp-contract=off)
  endif()
endfunction()
