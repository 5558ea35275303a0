# net: network models (range disc, built-in 802.11b DCF) and their registry. Depends on core only; no GSL
# (the CCK integral uses our own Gauss-Kronrod quadrature, checked against ns-3.37's GSL version to 1e-5 in PSR).
skyweave_add_component(net
  SOURCES
    registry.cpp loss_reason.cpp faults.cpp range_model.cpp
    dsss_rate.cpp dsss_error_model.cpp quadrature.cpp propagation.cpp wifi_airtime.cpp
    wifi_config.cpp wifi_model.cpp wifi_phy.cpp wifi_mac.cpp
  PUBLIC_DEPS skyweave::core
  TESTS
    dsss_error_model_test.cpp propagation_test.cpp wifi_airtime_test.cpp
    range_model_test.cpp faults_test.cpp registry_test.cpp wifi_model_test.cpp wifi_calibration_test.cpp)
