skyweave_add_component(mission
  SOURCES mission_plan.cpp qgc_plan.cpp waypoints_file.cpp mission_files.cpp json_lines.cpp number_text.cpp
  PUBLIC_DEPS skyweave::core
  PRIVATE_DEPS nlohmann_json::nlohmann_json
  TEST_DEPS nlohmann_json::nlohmann_json
  TESTS mission_plan_test.cpp qgc_plan_test.cpp waypoints_file_test.cpp mission_files_test.cpp json_lines_test.cpp)
