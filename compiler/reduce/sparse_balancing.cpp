#include "reduce/sparse_balancing.hpp"

#include <fmt/core.h>

#include <Eigen/LU>
#include <optional>

#include "analysis/dense_svd.hpp"
#include "model/algebraic_elimination.hpp"
#include "reduce/hsv_accuracy.hpp"
#include "reduce/marginal_subspaces.hpp"
#include "reduce/tall_matrices.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

class SparseBalancing final : public BalancingPath {
 public:
  SparseBalancing(const SparseStateSpace& model, const LowRankAdiOptions& adi, double margin,
                  BalancingUse use)
      : stable_(stable_part(model, margin)),
        use_(use),
        adi_(stable_, adi, [this](const Matrix& v, bool transposed) {
          return transposed ? marginal_.project_left(v, stable_.E)
                            : marginal_.project_right(v, stable_.E);
        }) {
    adi_.iterate_to(adi.residual_tolerance);
    balance();
    hsv_.stable_states = model.states() - marginal_.size();
    hsv_.all_resolved = false;
    kept_ = marginal_.kept;
    kept_.sample_time = model.sample_time;
    separation_.kept = marginal_.size();
    separation_.kept_by_proximity = marginal_.kept_by_proximity;
    separation_.condition = marginal_.condition;
    separation_.distance = marginal_.distance;
  }

  // ADI continued from its last iterate (reduce/low_rank_adi.hpp, LowRankAdi), then the SVD
  // and the accuracy estimate of the longer factors.
  bool continue_to_tolerance(double adi_tolerance) override {
    try {
      adi_.iterate_to(adi_tolerance);
    } catch (const NumericalError&) {
      balance();  // the factors are those restored (or, after a compression, the latest)
      throw;
    }
    balance();
    return true;
  }

  void end_refinement() override { adi_.release(); }

  const HsvSet& hsv() const override { return hsv_; }
  const StateSpace& kept_part() const override { return kept_; }
  const SeparationReport& separation() const override { return separation_; }
  const LowRankGramians* low_rank_run() const override { return &run(); }

  ReductionNotes notes() const override {
    ReductionNotes notes;
    if (marginal_.size() > 0) {
      notes.push_back(
          {NoteCode::kSparseMarginalPart,
           fmt::format("sparse path: {} marginal/unstable poles split off by shift-invert "
                       "Arnoldi ({} steps each side, shift {:.3g}) and kept exactly; spectral "
                       "projector norm {:.3g}",
                       marginal_.size(), marginal_.krylov_steps, marginal_.shift,
                       marginal_.condition)});
    }
    notes.push_back(
        {NoteCode::kSparseResolution,
         fmt::format("sparse low-rank path: ADI {} / {} iterations (residual {:.2e} / "
                     "{:.2e}), factor ranks {} / {}; the error bound sums the {} resolved "
                     "Hankel singular values only",
                     run().controllability.iterations, run().observability.iterations,
                     run().controllability.relative_residual, run().observability.relative_residual,
                     run().controllability.Z.cols(), run().observability.Z.cols(),
                     hsv_.sigma.size())});
    return notes;
  }

  bool supports(TruncationMethod method) const override {
    return method != TruncationMethod::kSingularPerturbation;
  }

  StateSpace reduce_stable_part(Index r, TruncationMethod method) const override {
    const Matrix& zc = run().controllability.Z;
    const Matrix& zo = run().observability.Z;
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
    out.A = er.solve(transposed_product(left, stable_.A * right));
    out.B = er.solve(transposed_product(left, stable_.B));
    out.C = stable_.C * right;
    out.D = stable_.D;
    out.sample_time = stable_.sample_time;
    return out;
  }

  std::optional<StateSpace> dense_stable_part() const override { return std::nullopt; }

 private:
  const LowRankGramians& run() const { return adi_.gramians(); }

  // Step 2 and the accuracy of the σ (reduce/hsv_accuracy.hpp), from the current factors.
  void balance() {
    const Matrix& zc = run().controllability.Z;
    const Matrix& zo = run().observability.Z;
    const Matrix product = transposed_product(zo, times_E(zc));
    svd_ = dense_svd(product, use_ == BalancingUse::kReduction);
    Index nonzero = 0;
    while (nonzero < svd_.sigma.size() && svd_.sigma(nonzero) > 0.0)
      ++nonzero;
    hsv_.sigma = svd_.sigma.head(nonzero);
    hsv_.relative_error = estimate_hsv_accuracy(product, hsv_.sigma, run()).relative_error;
  }

  Matrix times_E(const Matrix& x) const {
    return stable_.has_identity_E() ? x : Matrix(stable_.E * x);
  }

  // The model ADI and the projection run on: for a singular, structurally split E of index 1
  // the one with consistent B, C, D (model/algebraic_elimination.hpp); with the marginal and
  // unstable part split off (reduce/marginal_subspaces.hpp), B and C replaced by the stable
  // part's. Sets marginal_ on the way (members are initialized in declaration order).
  SparseStateSpace stable_part(const SparseStateSpace& model, double margin) {
    std::optional<SparseStateSpace> consistent = consistent_index_one_form(model);
    SparseStateSpace stable = consistent ? std::move(*consistent) : model;
    marginal_ = marginal_subspaces(stable, margin);
    stable.B = marginal_.Bs;
    stable.C = marginal_.Cs;
    return stable;
  }

  MarginalSubspaces marginal_;
  SparseStateSpace stable_;
  BalancingUse use_;
  LowRankAdi adi_;
  DenseSvd svd_;
  HsvSet hsv_;
  StateSpace kept_;
  SeparationReport separation_;
};

}  // namespace

std::unique_ptr<BalancingPath> sparse_balancing(const SparseStateSpace& model,
                                                const LowRankAdiOptions& adi,
                                                double stability_margin, BalancingUse use) {
  return std::make_unique<SparseBalancing>(model, adi, stability_margin, use);
}

}  // namespace rtmor
