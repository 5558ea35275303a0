#pragma once
// Adaptive Gauss-Kronrod (7/15-point) quadrature over a finite interval, global error control as QUADPACK's QAG:
// split [a, b] into `pieces` equal parts, then keep bisecting the part with the largest error estimate until the
// summed estimate is below max(abs_tol, rel_tol * |integral|) or `max_intervals` is reached. Internal to net.
#include <functional>

namespace skyweave::net::detail {

struct QuadratureResult {
  double value = 0.0;
  double error = 0.0;  // summed |K15 - G7| estimates (conservative)
  int intervals = 0;
  bool converged = false;
};

QuadratureResult integrate_gk15(const std::function<double(double)>& f, double a, double b, int pieces, double rel_tol,
                                double abs_tol, int max_intervals = 2000);

}  // namespace skyweave::net::detail
