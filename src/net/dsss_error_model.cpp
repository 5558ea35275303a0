#include "skyweave/net/dsss_error_model.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "quadrature.hpp"

namespace skyweave::net {
namespace {

// chip rate / bit rate factors of ns-3's DsssErrorRateModel (dsss-error-rate-model.cc): Eb/N0 = sinr * 22 MHz / R
constexpr double kDbpskGain = 22.0;  // 1 Mb/s
constexpr double kDqpskGain = 11.0;  // 2 Mb/s

double dbpsk_ber(double sinr) { return 0.5 * std::exp(-kDbpskGain * sinr); }

// Ferrari & Corazza eq. 8. The approximation exceeds 0.5 for Eb/N0 below ~0.5 (and diverges at 0); clamping it at
// 0.5 only changes chunks whose success probability is already below 1e-100.
double dqpsk_ber(double sinr) {
  const double x = kDqpskGain * sinr;
  if (!(x > 0.0)) return 0.5;
  const double c = (std::sqrt(2.0) + 1.0) / std::sqrt(8.0 * M_PI * std::sqrt(2.0));
  return std::min(0.5, c / std::sqrt(x) * std::exp(-(2.0 - std::sqrt(2.0)) * x));
}

// table of ln P16 over e in dB
constexpr double kTableLoDb = -20.0;
constexpr double kTableHiDb = 25.0;  // P16(316) ~ 1e-69: above this a chunk never fails in double precision
constexpr double kTableStepDb = 0.02;

struct Cck16Table {
  std::vector<double> ln_p16;
  Cck16Table() {
    const int n = static_cast<int>(std::lround((kTableHiDb - kTableLoDb) / kTableStepDb)) + 1;
    ln_p16.resize(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      const double e = std::pow(10.0, (kTableLoDb + kTableStepDb * i) / 10.0);
      ln_p16[static_cast<size_t>(i)] = std::log(cck16_symbol_error(e));
    }
  }
};

// immutable after construction (thread-safe function-local static); identical in every run
const Cck16Table& cck16_table() {
  static const Cck16Table table;
  return table;
}

double cck16_symbol_error_fast(double e) {
  if (!(e > 0.0)) return cck16_symbol_error(0.0);
  const double e_db = 10.0 * std::log10(e);
  if (e_db >= kTableHiDb) return 0.0;
  if (e_db < kTableLoDb) return cck16_symbol_error(e);
  const auto& t = cck16_table().ln_p16;
  const double pos = (e_db - kTableLoDb) / kTableStepDb;
  const size_t i = std::min(static_cast<size_t>(pos), t.size() - 2);
  const double frac = pos - static_cast<double>(i);
  return std::exp(t[i] + frac * (t[i + 1] - t[i]));
}

double log_success(double sinr, uint64_t nbits, DsssRate rate, bool exact) {
  if (nbits == 0) return 0.0;
  sinr = std::max(sinr, 0.0);
  const double n = static_cast<double>(nbits);
  auto p16 = [exact](double e) { return exact ? cck16_symbol_error(e) : cck16_symbol_error_fast(e); };
  switch (rate) {
    case DsssRate::k1Mbps: return n * std::log1p(-dbpsk_ber(sinr));
    case DsssRate::k2Mbps: return n * std::log1p(-dqpsk_ber(sinr));
    case DsssRate::k5_5Mbps:
      // Eb/N0 = 4 sinr, symbol energy e = 2 Eb/N0; 4 bits per symbol
      return n / 4.0 * std::log1p(-p16(8.0 * sinr));
    case DsssRate::k11Mbps:
      // Eb/N0 = 2 sinr, e = 4 Eb/N0, P256(e) = 1 - (1 - P16(e/2))^2; 8 bits per symbol
      return n / 8.0 * 2.0 * std::log1p(-p16(4.0 * sinr));
  }
  return 0.0;
}

}  // namespace

double cck16_symbol_error(double e) {
  // P16 = Phi(-b) + integral_{-b}^{inf} (1 - q(x)^7) phi(x) dx, q = 2 Phi(x+b) - 1 = erf((x+b)/sqrt 2).
  // Same value as 1 - integral q^7 phi, without the cancellation. Beyond x = 10 the integrand is below 1e-45 of
  // the result, so the upper limit is cut there.
  e = std::max(e, 0.0);
  const double b = std::sqrt(2.0 * e);
  const double tail = 0.5 * std::erfc(b / std::sqrt(2.0));
  const double lo = -b;
  const double hi = 10.0;
  if (lo >= hi) return tail;
  auto integrand = [b](double x) {
    const double u = (x + b) / std::sqrt(2.0);
    const double one_minus_q7 = -std::expm1(7.0 * std::log1p(-std::erfc(u)));
    return one_minus_q7 * std::exp(-0.5 * x * x) / std::sqrt(2.0 * M_PI);
  };
  const int pieces = std::max(4, static_cast<int>(std::ceil((hi - lo) / 2.5)));
  const auto r = detail::integrate_gk15(integrand, lo, hi, pieces, 1e-11, 1e-300);
  return std::min(1.0, tail + r.value);
}

double dsss_chunk_success_exact(double sinr, uint64_t nbits, DsssRate rate) {
  return std::min(1.0, std::exp(log_success(sinr, nbits, rate, true)));
}

double dsss_chunk_log_success(double sinr, uint64_t nbits, DsssRate rate) { return log_success(sinr, nbits, rate, false); }

double dsss_chunk_success(double sinr, uint64_t nbits, DsssRate rate) {
  return std::min(1.0, std::exp(dsss_chunk_log_success(sinr, nbits, rate)));
}

}  // namespace skyweave::net
