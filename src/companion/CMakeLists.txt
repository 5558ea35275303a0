# The real-drone runtime (`skyweave agent`): a mission beside a real flight controller, in the io layer of the
# dependency order. It writes its run folder with the emulator's Recorder (src/engine/recorder.hpp, an engine-private
# header it reaches through the include path below until that header is made public).
skyweave_add_component(companion
  SOURCES peer_table.cpp udp_ncu.cpp flight_events.cpp fc_signing.cpp agent_runtime.cpp run_summary.cpp
  PUBLIC_DEPS skyweave::core skyweave::agent skyweave::io skyweave::engine
  PRIVATE_DEPS asio::asio nlohmann_json::nlohmann_json
  TESTS peer_table_test.cpp udp_ncu_test.cpp fc_signing_test.cpp flight_events_test.cpp agent_runtime_test.cpp
  TEST_DEPS asio::asio nlohmann_json::nlohmann_json)
target_include_directories(skyweave_companion PRIVATE ${PROJECT_SOURCE_DIR}/src/engine)
