#pragma once
// 802.11b DSSS chunk error model, the formulas of ns-3's DsssErrorRateModel
// (src/wifi/model/non-ht/dsss-error-rate-model.cc):
// DBPSK (1 Mb/s), DQPSK (2 Mb/s), and CCK 5.5/11 Mb/s via the Pursley-Royster integral.
// Inputs: linear SINR (signal over noise + interference, noise over the receiver's noise bandwidth) and a
// chunk length in bits. The integral is evaluated by our own adaptive Gauss-Kronrod quadrature (no GSL).
#include <cstdint>

#include "skyweave/net/dsss_rate.hpp"

namespace skyweave::net {

/// Symbol error probability of 16-ary CCK at symbol energy-to-noise ratio `e` (linear), Pursley-Royster eq. 18:
/// P16(e) = 1 - integral_{-b}^{inf} [2 Phi(x+b) - 1]^7 phi(x) dx with b = sqrt(2e). Computed in complementary
/// form so that tiny error probabilities keep their relative precision. Slow (quadrature); see the tabulated use below.
double cck16_symbol_error(double e);

/// Success probability of a chunk of `nbits` bits at linear SINR `sinr`, straight from the formulas (slow for CCK).
double dsss_chunk_success_exact(double sinr, uint64_t nbits, DsssRate rate);

/// Natural log of the chunk success probability, for multiplying many chunks without underflow. CCK symbol errors
/// come from an immutable table of ln P16 (0.02 dB grid, built once per process on first use, ~0.1 s); the
/// interpolation error moves the 50 %/90 % thresholds by far less than 0.001 dB.
double dsss_chunk_log_success(double sinr, uint64_t nbits, DsssRate rate);

/// exp(dsss_chunk_log_success(...)).
double dsss_chunk_success(double sinr, uint64_t nbits, DsssRate rate);

}  // namespace skyweave::net
