# skyweave_bench: one Google Benchmark executable (found in the top-level CMakeLists.txt when SKYWEAVE_BUILD_BENCH
# is ON). `make bench` runs it. The ns-3 benchmark is built only with the ns-3 backend.
add_executable(skyweave_bench mavlink_bench.cpp net_bench.cpp autopilot_bench.cpp engine_bench.cpp planning_bench.cpp)
skyweave_target_defaults(skyweave_bench)
target_link_libraries(skyweave_bench PRIVATE
  skyweave::mavlink skyweave::net skyweave::autopilot skyweave::agent skyweave::engine skyweave::planning
  benchmark::benchmark benchmark::benchmark_main)
if(SKYWEAVE_HAVE_NS3)
  target_sources(skyweave_bench PRIVATE ns3_bench.cpp)
  target_link_libraries(skyweave_bench PRIVATE skyweave::net_ns3)
endif()
