#include "reduce/dense_balancing.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <limits>

#include "analysis/additive_decomposition.hpp"
#include "analysis/dense_svd.hpp"
#include "analysis/equilibration.hpp"
#include "analysis/frequency_limited_gramians.hpp"
#include "analysis/gramian_factors.hpp"
#include "analysis/leading_singular_vectors.hpp"
#include "analysis/reciprocal_condition.hpp"
#include "analysis/upper_triangular_product.hpp"
#include "reduce/hankel_norm_approximation.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

// T_L, T_R of the square-root method for the leading r singular triplets.
std::pair<Matrix, Matrix> square_root_projection(const Matrix& S, const Matrix& R,
                                                 const DenseSvd& svd, Index r) {
  const Vector scale = svd.sigma.head(r).cwiseSqrt().cwiseInverse();
  Matrix TL = scale.asDiagonal() * (svd.U.leftCols(r).transpose() * R);
  Matrix TR = (S * svd.V.leftCols(r)) * scale.asDiagonal();
  return {std::move(TL), std::move(TR)};
}

Matrix orthonormal_basis(const Matrix& M) {
  Eigen::HouseholderQR<Matrix> qr(M);
  return qr.householderQ() * Matrix::Identity(M.rows(), M.cols());
}

// (T_L As T_R, T_L Bs, Cs T_R) with D.
StateSpace project(const AdditiveDecomposition& parts, const Matrix& TL, const Matrix& TR,
                   const Matrix& D, double sample_time) {
  StateSpace out;
  out.A = TL * parts.As * TR;
  out.B = TL * parts.Bs;
  out.C = parts.Cs * TR;
  out.D = D;
  out.sample_time = sample_time;
  return out;
}

// Singular perturbation of a balanced model with the states after r set to steady state.
StateSpace singular_perturbation(const StateSpace& bal, Index r) {
  const Index n = bal.A.rows(), k = n - r;
  if (k == 0)
    return bal;
  const Matrix A11 = bal.A.topLeftCorner(r, r), A12 = bal.A.topRightCorner(r, k);
  Matrix A22 = bal.A.bottomRightCorner(k, k);
  // Continuous: 0 = A21 x1 + A22 x2 + B2 u.  Discrete: x2 = A21 x1 + A22 x2 + B2 u.
  if (bal.is_discrete())
    A22 -= Matrix::Identity(k, k);
  const Eigen::PartialPivLU<Matrix> lu(A22);
  if (!(reciprocal_condition(lu) > std::numeric_limits<double>::epsilon())) {
    throw NumericalError(
        "singular perturbation (spa): the eliminated block A22 of the balanced stable part is "
        "numerically singular; use --method bfsr or sr");
  }
  // Eigen's triangular solve touches element (0,0) of its right-hand side even when that has no
  // columns (undefined behaviour that UBSan reports), so empty right-hand sides are not solved.
  const auto solve = [&lu, k](const Matrix& rhs) {
    return rhs.cols() == 0 ? Matrix(k, 0) : Matrix(lu.solve(rhs));
  };
  const Matrix X = solve(bal.A.bottomLeftCorner(k, r));  // A22⁻¹ A21
  const Matrix Y = solve(bal.B.bottomRows(k));           // A22⁻¹ B2
  const Matrix C2 = bal.C.rightCols(k);
  StateSpace out;
  out.A = A11 - A12 * X;
  out.B = bal.B.topRows(r) - A12 * Y;
  out.C = bal.C.leftCols(r) - C2 * X;
  out.D = bal.D - C2 * Y;
  out.sample_time = bal.sample_time;
  return out;
}

class DenseBalancing final : public BalancingPath {
 public:
  DenseBalancing(const StateSpace& model, const StabilityRegion& region,
                 const std::vector<FrequencyBand>& bands)
      : D_(model.D), sample_time_(model.sample_time), frequency_limited_(!bands.empty()) {
    const bool discrete = model.is_discrete();
    const Equilibration scaled = equilibrate(model.A, model.B, model.C);
    parts_ = decompose_stable_unstable(scaled.A, scaled.B, scaled.C, model.D, discrete, region);
    const Index ns = parts_.As.rows();
    kept_.A = parts_.Au;
    kept_.B = parts_.Bu;
    kept_.C = parts_.Cu;
    kept_.D = Matrix::Zero(model.outputs(), model.inputs());
    kept_.sample_time = model.sample_time;
    separation_.kept = parts_.Au.rows();
    separation_.kept_by_proximity = parts_.kept_by_proximity;
    separation_.condition = parts_.separation_condition;
    separation_.distance = parts_.separation_distance;

    if (frequency_limited_) {
      if (discrete) {
        throw InputError({model.provenance.source_path},
                         fmt::format("the method fl-bfsr takes frequency bands of a "
                                     "continuous-time model, and this model is discrete "
                                     "(sample time {:g} s); reduce the continuous model",
                                     model.sample_time));
      }
      // The definite right-hand sides B̃ B̃ᵀ = |S_Ω Bs Bsᵀ + Bs Bsᵀ S_Ωᵀ| and likewise for C̃.
      const Matrix S = frequency_limited_operator(parts_.As, bands);
      const Matrix Bt = definite_rhs_factor(S * parts_.Bs, parts_.Bs);
      const Matrix Ct =
          definite_rhs_factor(S.transpose() * parts_.Cs.transpose(), parts_.Cs.transpose())
              .transpose();
      S_ = controllability_factor(parts_.As, Bt, false);
      R_ = observability_factor(parts_.As, Ct, false);
    } else {
      S_ = controllability_factor(parts_.As, parts_.Bs, discrete);
      R_ = observability_factor(parts_.As, parts_.Cs, discrete);
    }
    // Every σ now; the singular vectors only of the states a reduction keeps, once it knows
    // how many (analysis/leading_singular_vectors.hpp).
    svd_.emplace(upper_triangular_product(R_, S_));
    hsv_.sigma = svd_->sigma();
    hsv_.stable_states = ns;
    hsv_.floor =
        ns > 0 ? static_cast<double>(ns) * std::numeric_limits<double>::epsilon() * hsv_.sigma(0)
               : 0.0;
    Index minimal = 0;
    while (minimal < ns && hsv_.sigma(minimal) > hsv_.floor)
      ++minimal;
    hsv_.minimal_order = minimal;
  }

  const HsvSet& hsv() const override { return hsv_; }
  const StateSpace& kept_part() const override { return kept_; }
  const SeparationReport& separation() const override { return separation_; }
  ReductionNotes notes() const override { return {}; }
  bool supports(TruncationMethod method) const override {
    return (method == TruncationMethod::kFrequencyLimited) == frequency_limited_;
  }

  StateSpace reduce_stable_part(Index r, TruncationMethod method) const override {
    switch (method) {
      case TruncationMethod::kSquareRoot: {
        const auto [TL, TR] = square_root_projection(S_, R_, svd_->leading(r), r);
        return project(parts_, TL, TR, D_, sample_time_);
      }
      case TruncationMethod::kBalancingFree:
      case TruncationMethod::kFrequencyLimited: {
        const DenseSvd svd = svd_->leading(r);
        const Matrix X = orthonormal_basis(S_ * svd.V);
        const Matrix Y = orthonormal_basis(R_.transpose() * svd.U);
        const Eigen::PartialPivLU<Matrix> YtX(Y.transpose() * X);
        return project(parts_, YtX.solve(Y.transpose()), X, D_, sample_time_);
      }
      case TruncationMethod::kSingularPerturbation: {
        const Index minimal = *hsv_.minimal_order;
        const auto [TL, TR] = square_root_projection(S_, R_, svd_->leading(minimal), minimal);
        return singular_perturbation(project(parts_, TL, TR, D_, sample_time_), r);
      }
      case TruncationMethod::kHankelNorm: {
        const Index minimal = *hsv_.minimal_order;
        const auto [TL, TR] = square_root_projection(S_, R_, svd_->leading(minimal), minimal);
        return hankel_norm_approximation(project(parts_, TL, TR, D_, sample_time_),
                                         hsv_.sigma.head(minimal), r)
            .stable;
      }
    }
    throw std::logic_error("unknown truncation method");
  }

  std::optional<StateSpace> dense_stable_part() const override {
    StateSpace gs;
    gs.A = parts_.As;
    gs.B = parts_.Bs;
    gs.C = parts_.Cs;
    gs.D = D_;
    gs.sample_time = sample_time_;
    return gs;
  }

 private:
  Matrix D_;
  double sample_time_ = 0.0;
  AdditiveDecomposition parts_;
  StateSpace kept_;
  SeparationReport separation_;
  Matrix S_, R_;
  std::optional<LeadingSingularVectors> svd_;  // of R S
  HsvSet hsv_;
  bool frequency_limited_ = false;  // S_, R_ factor the definite frequency-limited Gramians
};

}  // namespace

std::unique_ptr<BalancingPath> dense_balancing(const StateSpace& model,
                                               const StabilityRegion& region, BalancingUse /*use*/,
                                               const std::vector<FrequencyBand>& bands) {
  // Either use costs the same here: the bidiagonalization behind every σ is also the first
  // step of the singular vectors, which are formed only for the kept states.
  return std::make_unique<DenseBalancing>(model, region, bands);
}

std::unique_ptr<BalancingPath> dense_balancing(const StateSpace& model, double stability_margin,
                                               BalancingUse use,
                                               const std::vector<FrequencyBand>& bands) {
  StabilityRegion region;
  region.margin = stability_margin;
  return dense_balancing(model, region, use, bands);
}

}  // namespace rtmor
