#include "reduce/balanced_truncation.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/additive_decomposition.hpp"
#include "analysis/dense_svd.hpp"
#include "analysis/equilibration.hpp"
#include "analysis/frequency_response.hpp"
#include "analysis/gramian_factors.hpp"
#include "analysis/hinf_norm.hpp"
#include "analysis/reciprocal_condition.hpp"
#include "analysis/upper_triangular_product.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

struct Realization {
  Matrix A, B, C, D;
};

void check_options(const ReductionOptions& options) {
  const int set = int(options.order.has_value()) + int(options.hsv_tolerance.has_value()) +
                  int(options.error_budget.has_value());
  if (set != 1) {
    throw InputError(options.where,
                     "exactly one of order, hsv tolerance and error budget is needed");
  }
  if (options.order && *options.order < 0)
    throw InputError(options.where, "the order must be >= 0");
  if (options.hsv_tolerance && !(*options.hsv_tolerance >= 0.0))
    throw InputError(options.where, "the HSV tolerance must be >= 0");
  if (options.error_budget && !(*options.error_budget >= 0.0))
    throw InputError(options.where, "the error budget must be >= 0");
  if (!(options.stability_margin >= 0.0))
    throw InputError(options.where, "the stability margin must be >= 0");
}

void add_note(std::string& notes, const std::string& note) {
  if (!notes.empty())
    notes += "\n";
  notes += note;
}

// Σ_{i>=r} σ_i for every r (tail(ns) = 0).
Vector tail_sums(const Vector& hsv) {
  Vector tail = Vector::Zero(hsv.size() + 1);
  for (Index i = hsv.size() - 1; i >= 0; --i)
    tail(i) = tail(i + 1) + hsv(i);
  return tail;
}

// The order of the reduced stable part that the options ask for, before clipping.
Index requested_stable_order(const ReductionOptions& options, const Vector& hsv, Index unstable,
                             std::string& notes) {
  const Index ns = hsv.size();
  if (options.order) {
    if (*options.order < unstable) {
      add_note(notes, fmt::format("order {} requested, but {} marginal/unstable states are kept "
                                  "exactly: order {}",
                                  *options.order, unstable, unstable));
    }
    return std::clamp<Index>(*options.order - unstable, 0, ns);
  }
  if (options.hsv_tolerance) {
    Index r = 0;
    while (r < ns && hsv(r) > *options.hsv_tolerance * hsv(0))
      ++r;
    return r;
  }
  const Vector tail = tail_sums(hsv);
  Index r = 0;
  while (r < ns && 2.0 * tail(r) > *options.error_budget)
    ++r;
  return r;
}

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

Realization project(const Matrix& As, const Matrix& Bs, const Matrix& Cs, const Matrix& TL,
                    const Matrix& TR) {
  return {TL * As * TR, TL * Bs, Cs * TR, Matrix()};
}

// Singular perturbation of a balanced (A, B, C, D) with the states after r set to steady state.
Realization singular_perturbation(const Realization& bal, Index r, bool discrete) {
  const Index n = bal.A.rows(), k = n - r;
  if (k == 0)
    return bal;
  const Matrix A11 = bal.A.topLeftCorner(r, r), A12 = bal.A.topRightCorner(r, k);
  const Matrix A21 = bal.A.bottomLeftCorner(k, r);
  Matrix A22 = bal.A.bottomRightCorner(k, k);
  // Continuous: 0 = A21 x1 + A22 x2 + B2 u.  Discrete: x2 = A21 x1 + A22 x2 + B2 u.
  if (discrete)
    A22 -= Matrix::Identity(k, k);
  const Eigen::PartialPivLU<Matrix> lu(A22);
  if (!(reciprocal_condition(lu) > std::numeric_limits<double>::epsilon())) {
    throw NumericalError("singular perturbation: the eliminated block A22 is numerically singular");
  }
  // Eigen's triangular solve touches element (0,0) of its right-hand side even when that has no
  // columns (undefined behaviour that UBSan reports), so empty right-hand sides are not solved.
  const auto solve = [&lu, k](const Matrix& rhs) {
    return rhs.cols() == 0 ? Matrix(k, 0) : Matrix(lu.solve(rhs));
  };
  const Matrix X = solve(bal.A.bottomLeftCorner(k, r));  // A22⁻¹ A21
  const Matrix Y = solve(bal.B.bottomRows(k));           // A22⁻¹ B2
  const Matrix C2 = bal.C.rightCols(k);
  return {A11 - A12 * X, bal.B.topRows(r) - A12 * Y, bal.C.leftCols(r) - C2 * X, bal.D - C2 * Y};
}

double largest_singular_value(const Eigen::MatrixXcd& M) {
  if (M.size() == 0)
    return 0.0;
  return Eigen::JacobiSVD<Eigen::MatrixXcd>(M).singularValues()(0);
}

}  // namespace

void require_a_kept_state(const ReductionOptions& options, const Vector& hsv, Index minimal_order,
                          Index stable_order, Index kept_unstable) {
  if (stable_order + kept_unstable > 0)
    return;
  const std::string feedthrough =
      "the reduced model would be the feedthrough D alone, and an rtmor model needs at least one "
      "state";
  // The floor ns*eps*sigma_1 is below sigma_1 whenever sigma_1 > 0, and the sparse path counts
  // the nonzero HSVs, so a minimal order 0 means sigma_1 = 0.
  if (minimal_order == 0) {
    throw InputError(options.where,
                     fmt::format("the reduction keeps no state: the model's input-output "
                                 "behaviour has no dynamics to keep, all Hankel singular values "
                                 "are 0 (no state is both reachable from the inputs and seen at "
                                 "the outputs: no inputs or outputs, or B or C zero); {}",
                                 feedthrough));
  }
  if (options.hsv_tolerance) {
    throw InputError(
        options.where,
        fmt::format("HSV tolerance {:g} keeps no state: it keeps sigma_i > {:g} * "
                    "sigma_1, and sigma_1 = {:.3e} is the largest; {}. Give a "
                    "tolerance below 1, which keeps sigma_1 at least",
                    *options.hsv_tolerance, *options.hsv_tolerance, hsv(0), feedthrough));
  }
  if (options.error_budget) {
    const double whole = 2.0 * hsv.sum();
    throw InputError(options.where,
                     fmt::format("error budget {:g} keeps no state: the bound 2*sum(sigma) of "
                                 "discarding every state is {:.3e} (sigma_1 = {:.3e}), within "
                                 "the budget; {}. Give a budget below {:.3e}",
                                 *options.error_budget, whole, hsv(0), feedthrough, whole));
  }
  throw InputError(options.where,
                   fmt::format("order 0 keeps no state (sigma_1 = {:.3e}); {}. Give an order "
                               ">= 1",
                               hsv(0), feedthrough));
}

ReductionResult reduce_balanced(const StateSpace& model, const ReductionOptions& options) {
  check_options(options);
  validate(model, model.provenance.source_path);
  const bool discrete = model.is_discrete();
  ReductionResult result;

  // 1. Equilibrate; 2. split off the part that is not stable.
  const Equilibration scaled = equilibrate(model.A, model.B, model.C);
  const AdditiveDecomposition parts = decompose_stable_unstable(
      scaled.A, scaled.B, scaled.C, model.D, discrete, options.stability_margin);
  const Index ns = parts.As.rows(), nu = parts.Au.rows();
  result.kept_unstable = nu;
  if (nu > 0) {
    add_note(result.notes, fmt::format("{} marginal/unstable states kept exactly (stability "
                                       "margin {:g})",
                                       nu, options.stability_margin));
  }

  // 3. Gramian factors and Hankel singular values of the stable part.
  const Matrix S = controllability_factor(parts.As, parts.Bs, discrete);
  const Matrix R = observability_factor(parts.As, parts.Cs, discrete);
  const DenseSvd svd = dense_svd(upper_triangular_product(R, S), /*vectors=*/true);
  result.hsv = svd.sigma;

  // 4. Order, clipped to the numerically minimal one.
  const double floor =
      ns > 0 ? static_cast<double>(ns) * std::numeric_limits<double>::epsilon() * svd.sigma(0)
             : 0.0;
  Index minimal = 0;
  while (minimal < ns && svd.sigma(minimal) > floor)
    ++minimal;
  result.minimal_order = minimal;
  Index rs = requested_stable_order(options, svd.sigma, nu, result.notes);
  require_a_kept_state(options, svd.sigma, minimal, std::min(rs, minimal), nu);
  if (rs > minimal) {
    add_note(result.notes,
             fmt::format("stable order clipped from {} to the numerically minimal {}: sigma_{} = "
                         "{:.3e} is below ns*eps*sigma_1 = {:.3e} (uncontrollable or "
                         "unobservable part removed)",
                         rs, minimal, minimal + 1, svd.sigma(minimal), floor));
    rs = minimal;
  }
  result.error_bound = 2.0 * tail_sums(svd.sigma)(rs);

  // 5. Project the stable part.
  Realization reduced;
  switch (options.method) {
    case TruncationMethod::kSquareRoot: {
      const auto [TL, TR] = square_root_projection(S, R, svd, rs);
      reduced = project(parts.As, parts.Bs, parts.Cs, TL, TR);
      reduced.D = model.D;
      break;
    }
    case TruncationMethod::kBalancingFree: {
      const Matrix X = orthonormal_basis(S * svd.V.leftCols(rs));
      const Matrix Y = orthonormal_basis(R.transpose() * svd.U.leftCols(rs));
      const Eigen::PartialPivLU<Matrix> YtX(Y.transpose() * X);
      reduced = project(parts.As, parts.Bs, parts.Cs, YtX.solve(Y.transpose()), X);
      reduced.D = model.D;
      break;
    }
    case TruncationMethod::kSingularPerturbation: {
      const auto [TL, TR] = square_root_projection(S, R, svd, minimal);
      Realization balanced = project(parts.As, parts.Bs, parts.Cs, TL, TR);
      balanced.D = model.D;
      reduced = singular_perturbation(balanced, rs, discrete);
      break;
    }
  }

  // 6. Gr = Gsr + Gu, and the measured errors on Gs − Gsr.
  const Index r = rs + nu, m = model.inputs(), p = model.outputs();
  StateSpace& out = result.reduced;
  out.A = Matrix::Zero(r, r);
  out.A.topLeftCorner(rs, rs) = reduced.A;
  out.A.bottomRightCorner(nu, nu) = parts.Au;
  out.B.resize(r, m);
  out.B << reduced.B, parts.Bu;
  out.C.resize(p, r);
  out.C << reduced.C, parts.Cu;
  out.D = reduced.D;
  out.sample_time = model.sample_time;
  out.input_names = model.input_names;
  out.output_names = model.output_names;
  out.state_names = default_names("z", r);
  out.units = model.units;
  out.provenance = model.provenance;
  result.order = r;

  StateSpace error;
  error.A = Matrix::Zero(ns + rs, ns + rs);
  error.A.topLeftCorner(ns, ns) = parts.As;
  error.A.bottomRightCorner(rs, rs) = reduced.A;
  error.B.resize(ns + rs, m);
  error.B << parts.Bs, reduced.B;
  error.C.resize(p, ns + rs);
  error.C << parts.Cs, -reduced.C;
  error.D = model.D - reduced.D;
  error.sample_time = model.sample_time;
  result.dc_gain_error =
      largest_singular_value(FrequencyResponse(error).at_point(discrete ? 1.0 : 0.0));
  if (ns + rs <= options.hinf_error_max_states) {
    result.hinf_error = hinf_norm(error).value;
  } else {
    add_note(result.notes, fmt::format("hinf_error not computed: the error system has {} states "
                                       "(limit {})",
                                       ns + rs, options.hinf_error_max_states));
  }
  return result;
}

TruncationMethod parse_truncation_method(const std::string& name) {
  if (name == "sr")
    return TruncationMethod::kSquareRoot;
  if (name == "bfsr")
    return TruncationMethod::kBalancingFree;
  if (name == "spa")
    return TruncationMethod::kSingularPerturbation;
  throw InputError({"--method"}, "expected one of sr, bfsr, spa, found '" + name + "'");
}

std::string to_string(TruncationMethod method) {
  switch (method) {
    case TruncationMethod::kSquareRoot:
      return "sr";
    case TruncationMethod::kBalancingFree:
      return "bfsr";
    case TruncationMethod::kSingularPerturbation:
      return "spa";
  }
  return "bfsr";
}

}  // namespace rtmor
