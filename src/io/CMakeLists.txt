skyweave_add_component(io
  SOURCES pacer.cpp
  PUBLIC_DEPS skyweave::core Threads::Threads)
