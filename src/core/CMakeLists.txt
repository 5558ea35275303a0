skyweave_add_component(core
  SOURCES rng.cpp geo.cpp event_queue.cpp settings.cpp text_file.cpp suggest.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS GeographicLib::GeographicLib
  TESTS rng_test.cpp geo_test.cpp event_queue_test.cpp settings_test.cpp text_file_test.cpp suggest_test.cpp)
