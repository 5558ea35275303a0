# skyweave_bench: one Google Benchmark executable built from every bench/*_bench.cpp present.
# Components add a file here (e.g. net_bench.cpp) and, if needed, their library to SKYWEAVE_BENCH_LIBS.
find_package(benchmark REQUIRED)

file(GLOB SKYWEAVE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)

set(SKYWEAVE_BENCH_LIBS
  skyweave::mavlink
  # add further component libraries here as their benchmarks appear, e.g.:
  # skyweave::net
  # skyweave::vehicle
)

foreach(lib skyweave_net skyweave_autopilot skyweave_agent skyweave_engine)
  if(TARGET ${lib})
    list(APPEND SKYWEAVE_BENCH_LIBS ${lib})
  endif()
endforeach()
if(NOT TARGET skyweave_engine)
  list(FILTER SKYWEAVE_BENCH_SOURCES EXCLUDE REGEX "engine_bench.cpp$")
endif()
if(TARGET skyweave_net_ns3)
  list(APPEND SKYWEAVE_BENCH_LIBS skyweave_net_ns3)
endif()

add_executable(skyweave_bench ${SKYWEAVE_BENCH_SOURCES})
skyweave_target_defaults(skyweave_bench)
target_link_libraries(skyweave_bench PRIVATE ${SKYWEAVE_BENCH_LIBS} benchmark::benchmark benchmark::benchmark_main)
