skyweave_add_component(io
  SOURCES pacer.cpp signal_name.cpp gcs_links.cpp byte_link.cpp ncu_wire.cpp external_fc_links.cpp ncu_bridge.cpp ncu_port.cpp
    web_server.cpp view_frames.cpp live_view.cpp run_replay.cpp
  PUBLIC_DEPS skyweave::core skyweave::engine
  PRIVATE_DEPS asio::asio Threads::Threads nlohmann_json::nlohmann_json skyweave::analysis
  TESTS pacer_test.cpp gcs_links_test.cpp byte_link_test.cpp ncu_wire_test.cpp external_fc_links_test.cpp ncu_bridge_test.cpp
        ncu_port_test.cpp live_view_test.cpp
  TEST_DEPS asio::asio nlohmann_json::nlohmann_json)
# websocketpp 0.8 (Debian's libwebsocketpp-dev) does not compile as C++20 (its templates name constructors as
# basic<...>(), which C++20 forbids), so its one translation unit is C++17; web_server.hpp is plain C++17 too.
set_source_files_properties(web_server.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
if(NOT WEBSOCKETPP_INCLUDE_DIR STREQUAL "/usr/include")  # a system directory given with -I breaks #include_next
  set_source_files_properties(web_server.cpp PROPERTIES INCLUDE_DIRECTORIES "${WEBSOCKETPP_INCLUDE_DIR}")
endif()
