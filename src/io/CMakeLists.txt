skyweave_add_component(io
  SOURCES pacer.cpp signal_name.cpp gcs_links.cpp byte_link.cpp ncu_wire.cpp external_fc_links.cpp ncu_bridge.cpp ncu_port.cpp
  PUBLIC_DEPS skyweave::core skyweave::engine
  PRIVATE_DEPS asio::asio Threads::Threads
  TESTS pacer_test.cpp gcs_links_test.cpp byte_link_test.cpp ncu_wire_test.cpp external_fc_links_test.cpp ncu_bridge_test.cpp
        ncu_port_test.cpp
  TEST_DEPS asio::asio)
