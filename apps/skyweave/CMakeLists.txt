add_executable(skyweave main.cpp run_command.cpp analyze_command.cpp registries.cpp)
skyweave_target_defaults(skyweave)
target_link_libraries(skyweave PRIVATE skyweave::engine skyweave::io skyweave::analysis CLI11::CLI11
  skyweave::version)
if(SKYWEAVE_HAVE_NS3)
  target_link_libraries(skyweave PRIVATE skyweave::net_ns3)
endif()
set_target_properties(skyweave PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS skyweave RUNTIME)
