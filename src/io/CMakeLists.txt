set(io_sources pacer.cpp)
if(TARGET skyweave_engine)
  list(APPEND io_sources gcs_links.cpp)
endif()
skyweave_add_component(io
  SOURCES ${io_sources}
  PUBLIC_DEPS skyweave::core Threads::Threads
  TESTS pacer_test.cpp gcs_links_test.cpp)
if(TARGET skyweave_engine)
  target_link_libraries(skyweave_io PUBLIC skyweave::engine)
endif()
