skyweave_add_component(engine
  SOURCES scenario_loader.cpp simulation.cpp agent_host.cpp recorder.cpp worker_pool.cpp external_fc.cpp follow_metrics.cpp path_meter.cpp
  PUBLIC_DEPS skyweave::core skyweave::agent skyweave::net skyweave::autopilot skyweave::mavlink
  PRIVATE_DEPS yaml-cpp nlohmann_json::nlohmann_json Threads::Threads
  TESTS csv_line_test.cpp scenario_loader_test.cpp scenario_limits_test.cpp simulation_threads_test.cpp simulation_phases_test.cpp input_fuzz_test.cpp
    external_fc_scenario_test.cpp external_fc_test.cpp follow_metrics_test.cpp path_meter_test.cpp bridge_hooks_test.cpp
    agent_host_test.cpp run_observer_test.cpp
  TEST_DEPS yaml-cpp skyweave_testing nlohmann_json::nlohmann_json)
# the input fuzz test also builds each scenario's network model, the ns-3 one included when it exists
if(SKYWEAVE_BUILD_TESTS AND SKYWEAVE_HAVE_NS3)
  target_link_libraries(skyweave_engine_tests PRIVATE skyweave::net_ns3)
endif()
