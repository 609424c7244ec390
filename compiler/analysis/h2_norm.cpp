#include "analysis/h2_norm.hpp"

#include <cmath>
#include <limits>

#include "analysis/gramian_factors.hpp"
#include "analysis/poles.hpp"
#include "analysis/real_schur.hpp"

namespace rtmor {

double h2_norm(const StateSpace& model) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  const bool discrete = model.is_discrete();
  if (!discrete && model.D.size() > 0 && model.D.cwiseAbs().maxCoeff() > 0.0)
    return kInfinity;
  const double feedthrough = discrete ? model.D.squaredNorm() : 0.0;
  if (model.states() == 0)
    return std::sqrt(feedthrough);
  const SystemSchur schur = real_schur_of_system(model.A, model.B, model.C);
  for (const auto& l : schur.eigenvalues) {
    if (classify_pole(l, discrete, 0.0) != PoleClass::kStable)
      return kInfinity;
  }
  const Matrix S = controllability_factor(schur.T, schur.ZtB, discrete);
  return std::sqrt((schur.CZ * S).squaredNorm() + feedthrough);
}

}  // namespace rtmor
