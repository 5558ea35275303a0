#include "quadrature.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace skyweave::net::detail {
namespace {

// Kronrod 15-point abscissae (positive half) and weights; Gauss 7-point weights at the odd abscissae.
constexpr double kXgk[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                            0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                            0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                            0.207784955007898467600689403773245, 0.0};
constexpr double kWgk[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                            0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                            0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                            0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr double kWg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                           0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Piece {
  double a, b, value, error;
};

Piece gk15(const std::function<double(double)>& f, double a, double b) {
  const double center = 0.5 * (a + b);
  const double half = 0.5 * (b - a);
  const double fc = f(center);
  double kronrod = fc * kWgk[7];
  double gauss = fc * kWg[3];
  for (int j = 0; j < 7; ++j) {
    const double dx = half * kXgk[j];
    const double sum = f(center - dx) + f(center + dx);
    kronrod += kWgk[j] * sum;
    if (j % 2 == 1) gauss += kWg[j / 2] * sum;
  }
  return Piece{a, b, kronrod * half, std::fabs((kronrod - gauss) * half)};
}

}  // namespace

QuadratureResult integrate_gk15(const std::function<double(double)>& f, double a, double b, int pieces, double rel_tol,
                                double abs_tol, int max_intervals) {
  QuadratureResult r;
  if (!(b > a)) return QuadratureResult{0.0, 0.0, 0, true};
  pieces = std::max(1, pieces);
  std::vector<Piece> parts;
  parts.reserve(static_cast<size_t>(std::max(pieces, max_intervals)) + 1);
  const double width = (b - a) / pieces;
  for (int i = 0; i < pieces; ++i) {
    const double lo = a + width * i;
    const double hi = (i + 1 == pieces) ? b : a + width * (i + 1);
    parts.push_back(gk15(f, lo, hi));
  }
  auto by_error = [](const Piece& x, const Piece& y) { return x.error < y.error; };
  std::make_heap(parts.begin(), parts.end(), by_error);
  for (;;) {
    double value = 0.0, error = 0.0;
    for (const auto& p : parts) {
      value += p.value;
      error += p.error;
    }
    r.value = value;
    r.error = error;
    r.intervals = static_cast<int>(parts.size());
    if (error <= std::max(abs_tol, rel_tol * std::fabs(value))) {
      r.converged = true;
      return r;
    }
    if (static_cast<int>(parts.size()) >= max_intervals) return r;
    // bisect the worst piece
    std::pop_heap(parts.begin(), parts.end(), by_error);
    const Piece worst = parts.back();
    parts.pop_back();
    const double mid = 0.5 * (worst.a + worst.b);
    parts.push_back(gk15(f, worst.a, mid));
    std::push_heap(parts.begin(), parts.end(), by_error);
    parts.push_back(gk15(f, mid, worst.b));
    std::push_heap(parts.begin(), parts.end(), by_error);
  }
}

}  // namespace skyweave::net::detail
