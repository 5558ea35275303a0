add_subdirectory(integration)
add_subdirectory(interop)
add_subdirectory(cli)
add_subdirectory(golden)
