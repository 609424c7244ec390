#include "analysis/hankel_singular_values.hpp"

#include "analysis/additive_decomposition.hpp"
#include "analysis/dense_svd.hpp"
#include "analysis/equilibration.hpp"
#include "analysis/gramian_factors.hpp"
#include "analysis/upper_triangular_product.hpp"

namespace rtmor {

Vector hankel_singular_values(const Matrix& S, const Matrix& R) {
  return dense_svd(upper_triangular_product(R, S), /*vectors=*/false).sigma;
}

HankelSingularValues hankel_singular_values(const StateSpace& model, double stability_margin) {
  const bool discrete = model.is_discrete();
  const Equilibration scaled = equilibrate(model.A, model.B, model.C);
  const AdditiveDecomposition parts =
      decompose_stable_unstable(scaled.A, scaled.B, scaled.C, model.D, discrete, stability_margin);
  HankelSingularValues out;
  out.unstable_states = parts.Au.rows();
  out.hsv = hankel_singular_values(controllability_factor(parts.As, parts.Bs, discrete),
                                   observability_factor(parts.As, parts.Cs, discrete));
  return out;
}

}  // namespace rtmor
