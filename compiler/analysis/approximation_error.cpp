#include "analysis/approximation_error.hpp"

#include <Eigen/SVD>

#include "analysis/dc_gain.hpp"
#include "analysis/hinf_norm.hpp"

namespace rtmor {

StateSpace difference(const StateSpace& g, const StateSpace& h) {
  const Index n = g.states(), r = h.states();
  StateSpace e;
  e.A = Matrix::Zero(n + r, n + r);
  e.A.topLeftCorner(n, n) = g.A;
  e.A.bottomRightCorner(r, r) = h.A;
  e.B.resize(n + r, g.inputs());
  e.B << g.B, h.B;
  e.C.resize(g.outputs(), n + r);
  e.C << g.C, -h.C;
  e.D = g.D - h.D;
  e.sample_time = g.sample_time;
  return e;
}

double largest_singular_value(const Eigen::MatrixXcd& M) {
  if (M.size() == 0)
    return 0.0;
  return Eigen::JacobiSVD<Eigen::MatrixXcd>(M).singularValues()(0);
}

ApproximationError approximation_error(const StateSpace& g, const StateSpace& h,
                                       Index hinf_max_states) {
  ApproximationError out;
  const std::optional<Matrix> g0 = dc_gain(g), h0 = dc_gain(h);
  if (g0 && h0)
    out.dc_gain = largest_singular_value((*g0 - *h0).cast<std::complex<double>>());
  if (g.states() + h.states() <= hinf_max_states) {
    const double norm = hinf_norm(difference(g, h)).value;
    if (std::isfinite(norm))
      out.hinf = norm;
  }
  return out;
}

}  // namespace rtmor
