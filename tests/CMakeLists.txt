add_subdirectory(integration)
add_subdirectory(interop)
