# skyweave::testing: MissionRun, a fixture that flies missions on the real engine for mission authors' unit tests.
# It needs no test framework; its own tests use GTest.
skyweave_add_component(testing
  SOURCES mission_run.cpp run_result.cpp
  PUBLIC_DEPS skyweave::agent skyweave::engine skyweave::analysis skyweave::net skyweave::autopilot skyweave::core
  TESTS mission_run_test.cpp)
