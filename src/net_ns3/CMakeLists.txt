# Optional ns-3.37 network backend (GPL-2.0-only ns-3): only added when SKYWEAVE_HAVE_NS3 is ON, and the only
# component that includes ns-3 headers. Public header: include/skyweave/net_ns3/ns3_network_model.hpp (no ns-3);
# register_ns3_network_model() adds its models to the net component's registry.
set(NET_NS3_SOURCES ns3_network_model.cpp lrwpan_network_model.cpp ns3_session.cpp packet_ledger.cpp
    ns3_topology.cpp ns3_attributes.cpp ns3_config.cpp frame_classifier.cpp wire_header.cpp ns3_registration.cpp)
set(NET_NS3_TESTS wire_header_test.cpp ns3_config_test.cpp ns3_network_model_test.cpp ns3_routing_test.cpp
    ns3_calibration_test.cpp ns3_arp_test.cpp ns3_loss_reason_test.cpp lrwpan_network_model_test.cpp
    ns3_registration_test.cpp cross_model_calibration_test.cpp)

skyweave_add_component(net_ns3
  SOURCES ${NET_NS3_SOURCES}
  PUBLIC_DEPS skyweave::core skyweave::net
  PRIVATE_DEPS ns3::libcore ns3::libnetwork ns3::libinternet ns3::libwifi ns3::libmobility ns3::libpropagation
               ns3::libolsr ns3::libaodv ns3::libdsdv ns3::libtraffic-control
               ns3::liblr-wpan ns3::libspectrum
  TESTS ${NET_NS3_TESTS})
target_compile_definitions(skyweave_net_ns3 PUBLIC SKYWEAVE_HAVE_NS3=1)
