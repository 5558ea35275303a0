skyweave_add_component(analysis
  SOURCES run_data.cpp experiments.cpp flight.cpp
  PUBLIC_DEPS skyweave::core
  PRIVATE_DEPS nlohmann_json::nlohmann_json
  TESTS experiments_test.cpp)
