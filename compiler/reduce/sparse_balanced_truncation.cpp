#include "reduce/sparse_balanced_truncation.hpp"

#include <fmt/core.h>
#include <Eigen/LU>

#include "analysis/dense_svd.hpp"
#include "reduce/tall_matrices.hpp"
#include "support/errors.hpp"

namespace rtmor {

namespace {

Matrix times_E(const SparseStateSpace& model, const Matrix& x) {
  if (model.has_identity_E())
    return x;
  return model.E * x;
}

// Order r from the options: fixed, by relative HSV tolerance, or by error budget; `notes`
// says when the request had to be clipped to the computed rank.
Index choose_order(const Vector& hsv, const ReductionOptions& options, std::string& notes) {
  const Index available = hsv.size();
  if (options.order) {
    if (*options.order > available) {
      notes += fmt::format(
          "order {} requested, but only {} Hankel singular values are resolved by low-rank "
          "ADI; order clipped to {}. ",
          *options.order, available, available);
      return available;
    }
    return std::max<Index>(*options.order, 0);
  }
  if (options.hsv_tolerance) {
    Index r = 0;
    while (r < available && hsv(r) > *options.hsv_tolerance * hsv(0))
      ++r;
    return r;
  }
  if (options.error_budget) {
    // Smallest r with 2·Σ_{i>r} σ_i <= budget.
    double tail = 2.0 * hsv.sum();
    Index r = 0;
    while (r < available && tail > *options.error_budget) {
      tail -= 2.0 * hsv(r);
      ++r;
    }
    return r;
  }
  throw InputError({}, "balanced truncation needs an order, an HSV tolerance or an error budget");
}

}  // namespace

SparseHankelResult sparse_hankel_singular_values(const SparseStateSpace& model,
                                                 const LowRankAdiOptions& adi) {
  SparseHankelResult result;
  result.gramians = low_rank_gramians(model, adi);
  const Matrix& zc = result.gramians.controllability.Z;
  const Matrix& zo = result.gramians.observability.Z;
  result.hsv = dense_svd(transposed_product(zo, times_E(model, zc)), false).sigma;
  return result;
}

ReductionResult reduce_balanced_sparse(const SparseStateSpace& model,
                                       const ReductionOptions& options,
                                       const LowRankAdiOptions& adi, LowRankGramians* statistics) {
  if (options.method == TruncationMethod::kSingularPerturbation)
    throw InputError({model.provenance.source_path},
                     "singular perturbation (spa) needs the dense path; use sr or bfsr, or "
                     "--dense");
  const LowRankGramians gramians = low_rank_gramians(model, adi);
  const Matrix& zc = gramians.controllability.Z;
  const Matrix& zo = gramians.observability.Z;
  const DenseSvd svd = dense_svd(transposed_product(zo, times_E(model, zc)), true);

  ReductionResult result;
  result.hsv = svd.sigma;
  // σ = 0 carry no information (rank deficiency of Zo^T E Zc); they are not HSVs to report.
  Index nonzero = 0;
  while (nonzero < result.hsv.size() && result.hsv(nonzero) > 0.0)
    ++nonzero;
  result.hsv.conservativeResize(nonzero);
  const Index r = choose_order(result.hsv, options, result.notes);
  require_a_kept_state(options, result.hsv, result.hsv.size(), r, 0);

  Matrix right, left;  // T_R, T_L (n x r)
  if (options.method == TruncationMethod::kSquareRoot) {
    const Vector scale = result.hsv.head(r).cwiseSqrt().cwiseInverse();
    right = tall_product(zc, svd.V.leftCols(r) * scale.asDiagonal());
    left = tall_product(zo, svd.U.leftCols(r) * scale.asDiagonal());
  } else {
    right = orthonormal_columns(tall_product(zc, svd.V.leftCols(r)));
    left = orthonormal_columns(tall_product(zo, svd.U.leftCols(r)));
  }
  const Matrix er = transposed_product(left, times_E(model, right));
  const Eigen::PartialPivLU<Matrix> er_lu(er);

  StateSpace& reduced = result.reduced;
  reduced.A = er_lu.solve(transposed_product(left, model.A * right));
  reduced.B = er_lu.solve(transposed_product(left, model.B));
  reduced.C = model.C * right;
  reduced.D = model.D;
  reduced.sample_time = model.sample_time;
  reduced.input_names = model.input_names;
  reduced.output_names = model.output_names;
  reduced.units = model.units;
  reduced.provenance = model.provenance;
  fill_default_names(reduced);

  result.order = r;
  result.kept_unstable = 0;
  result.error_bound = 2.0 * result.hsv.tail(result.hsv.size() - r).sum();
  result.notes += fmt::format(
      "sparse low-rank path: ADI {} / {} iterations (residual {:.2e} / {:.2e}), factor ranks "
      "{} / {}; the error bound sums the {} resolved Hankel singular values only.",
      gramians.controllability.iterations, gramians.observability.iterations,
      gramians.controllability.relative_residual, gramians.observability.relative_residual,
      zc.cols(), zo.cols(), result.hsv.size());
  if (statistics)
    *statistics = gramians;
  return result;
}

}  // namespace rtmor
