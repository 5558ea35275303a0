skyweave_add_component(analysis
  SOURCES run_data.cpp experiments.cpp telemetry_data.cpp report_data.cpp flight.cpp
  PUBLIC_DEPS skyweave::core
  PRIVATE_DEPS nlohmann_json::nlohmann_json
  TESTS experiments_test.cpp report_data_test.cpp)
