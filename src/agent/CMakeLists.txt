skyweave_add_component(agent
  SOURCES mcu.cpp mission_client.cpp param_client.cpp mission_registry.cpp mission_params.cpp missions/builtin_missions.cpp
          missions/mission_steps.cpp missions/takeoff_loiter_land.cpp missions/link_probe.cpp missions/relay_circle.cpp
          missions/fly_mission.cpp missions/coverage.cpp missions/follow_geometry.cpp missions/leader_follower.cpp
          coro/mission_context.cpp coro/coroutine_mission.cpp
  PUBLIC_DEPS skyweave::core skyweave::mavlink skyweave::mission
  PRIVATE_DEPS skyweave::planning  # the coverage mission plans its path when it is created
  TEST_DEPS yaml-cpp nlohmann_json::nlohmann_json
  TESTS mcu_test.cpp missions/follow_geometry_test.cpp missions/leader_follower_test.cpp mission_client_test.cpp mission_params_test.cpp param_client_test.cpp missions/fly_mission_test.cpp missions/coverage_test.cpp
        coro/task_test.cpp coro/coroutine_mission_test.cpp coro/coroutine_engine_test.cpp
        coro/protocol_awaitables_test.cpp coro/vehicle_events_test.cpp)
# coroutine missions are also flown in the real engine (coro/coroutine_engine_test.cpp)
if(TARGET skyweave_agent_tests)
  target_link_libraries(skyweave_agent_tests PRIVATE skyweave::engine skyweave::testing)
endif()
