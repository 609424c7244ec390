#include "reduce/sparse_balancing.hpp"

#include <fmt/core.h>

#include <Eigen/LU>
#include <optional>

#include "analysis/dense_svd.hpp"
#include "model/algebraic_elimination.hpp"
#include "reduce/tall_matrices.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

class SparseBalancing final : public BalancingPath {
 public:
  SparseBalancing(const SparseStateSpace& model, const LowRankAdiOptions& adi, BalancingUse use)
      : consistent_(consistent_index_one_form(model)),
        model_(consistent_ ? *consistent_ : model),
        run_(low_rank_gramians(model_, adi)) {
    const Matrix& zc = run_.controllability.Z;
    const Matrix& zo = run_.observability.Z;
    svd_ = dense_svd(transposed_product(zo, times_E(zc)), use == BalancingUse::kReduction);
    Index nonzero = 0;
    while (nonzero < svd_.sigma.size() && svd_.sigma(nonzero) > 0.0)
      ++nonzero;
    hsv_.sigma = svd_.sigma.head(nonzero);
    hsv_.stable_states = model.states();
    hsv_.all_resolved = false;
    kept_.A = Matrix(0, 0);
    kept_.B = Matrix(0, model.inputs());
    kept_.C = Matrix(model.outputs(), 0);
    kept_.D = Matrix::Zero(model.outputs(), model.inputs());
    separation_.distance = std::numeric_limits<double>::infinity();
  }

  const HsvSet& hsv() const override { return hsv_; }
  const StateSpace& kept_part() const override { return kept_; }
  const SeparationReport& separation() const override { return separation_; }
  const LowRankGramians* low_rank_run() const override { return &run_; }

  ReductionNotes notes() const override {
    return {{NoteCode::kSparseResolution,
             fmt::format("sparse low-rank path: ADI {} / {} iterations (residual {:.2e} / "
                         "{:.2e}), factor ranks {} / {}; the error bound sums the {} resolved "
                         "Hankel singular values only",
                         run_.controllability.iterations, run_.observability.iterations,
                         run_.controllability.relative_residual,
                         run_.observability.relative_residual, run_.controllability.Z.cols(),
                         run_.observability.Z.cols(), hsv_.sigma.size())}};
  }

  bool supports(TruncationMethod method) const override {
    return method != TruncationMethod::kSingularPerturbation;
  }

  StateSpace reduce_stable_part(Index r, TruncationMethod method) const override {
    const Matrix& zc = run_.controllability.Z;
    const Matrix& zo = run_.observability.Z;
    Matrix right, left;  // T_R, T_L (n x r)
    if (method == TruncationMethod::kSquareRoot) {
      const Vector scale = hsv_.sigma.head(r).cwiseSqrt().cwiseInverse();
      right = tall_product(zc, svd_.V.leftCols(r) * scale.asDiagonal());
      left = tall_product(zo, svd_.U.leftCols(r) * scale.asDiagonal());
    } else {
      right = orthonormal_columns(tall_product(zc, svd_.V.leftCols(r)));
      left = orthonormal_columns(tall_product(zo, svd_.U.leftCols(r)));
    }
    const Eigen::PartialPivLU<Matrix> er(transposed_product(left, times_E(right)));
    StateSpace out;
    out.A = er.solve(transposed_product(left, model_.A * right));
    out.B = er.solve(transposed_product(left, model_.B));
    out.C = model_.C * right;
    out.D = model_.D;
    out.sample_time = model_.sample_time;
    return out;
  }

  std::optional<StateSpace> dense_stable_part() const override { return std::nullopt; }

 private:
  Matrix times_E(const Matrix& x) const {
    return model_.has_identity_E() ? x : Matrix(model_.E * x);
  }

  // A singular, structurally split E of index 1: the model with consistent B, C, D
  // (model/algebraic_elimination.hpp), on which ADI and the projection run unchanged.
  std::optional<SparseStateSpace> consistent_;
  const SparseStateSpace& model_;
  LowRankGramians run_;
  DenseSvd svd_;
  HsvSet hsv_;
  StateSpace kept_;
  SeparationReport separation_;
};

}  // namespace

std::unique_ptr<BalancingPath> sparse_balancing(const SparseStateSpace& model,
                                                const LowRankAdiOptions& adi, BalancingUse use) {
  return std::make_unique<SparseBalancing>(model, adi, use);
}

}  // namespace rtmor
