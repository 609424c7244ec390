// An a-posteriori estimate of how accurate the Hankel singular values of the sparse path are.
//
// Purpose
//   Low-rank ADI (reduce/low_rank_adi.hpp) stops on the relative residual of each Lyapunov
//   equation, and the HSVs are the singular values of M = Zoᵀ E Zc. A small residual does not
//   make small HSVs accurate: when σ₁ is tiny against ‖Zc‖‖Zo‖ (inputs and outputs far apart
//   on a heat lattice) the missing part of the Gramians, small in norm, may overlap the other
//   factor much more than the computed part does, and σ₁ comes out tens of percent low while
//   both residuals say "converged". This estimates the error of every σ_i from the run itself.
//
// Method
//   ADI only appends columns, so a column prefix of each factor is an earlier iterate, and the
//   HSVs of an earlier iterate are the singular values of a leading block of the M already
//   formed: no n-sized work, one SVD (values only) of a block of M. The iterate compared is, for
//   each factor, the last one whose relative residual was at least kResidualStep (10) times the
//   final one (usually the one before the last step; the start, Z = [] with residual 1, when
//   none was). The estimate of σ_i is its relative change since then, |σ_i − σ_i'| / σ_i.
//   The σ_i of the iterates grow monotonically towards the limit (X_j ⪯ X_{j+1} ⪯ X, and
//   appending rows and columns to M only raises its singular values), so a change that is
//   still large says the σ are not converged; with an error proportional to the residual the
//   change is 0.9 times the error left.
//
// Numerical aspects
//   An estimate, not a bound. Measured on heat lattices against the dense path (tests/sparse/
//   test_hsv_accuracy.cpp, docs/performance.md): where the leading σ converge late (inputs and
//   outputs far apart: the last small shifts bring most of σ₁) the estimate was 10 to 10³ times
//   the actual error (it warns, as it should); where they converge early it can be below the
//   actual error, which was then below 1e-6 itself (2.5e-7 against an estimate of 4e-9 on
//   σ₃ of a 4 x 100 lattice at --adi-tol 1e-10). σ_i below about ε·‖M‖ are round-off in every
//   iterate. After a column compression (only factors of more than about 1 GiB) the earlier
//   iterates are no longer prefixes: the estimate then compares with the start, i.e. says 1.
#pragma once

#include <vector>

#include "reduce/low_rank_adi.hpp"
#include "reduce/reduction_notes.hpp"

namespace rtmor {

// Residual reduction between the iterates compared.
inline constexpr double kResidualStep = 10.0;
// The relative accuracy the leading σ must reach to count as resolved.
inline constexpr double kHsvResolution = 1e-6;

struct HsvAccuracy {
  Vector relative_error;                      // per σ_i, the estimate above (at most 1)
  Index earlier_columns_controllability = 0;  // the columns of the first earlier iterate
  Index earlier_columns_observability = 0;
};

// `product` = Zoᵀ E Zc of the final factors, `sigma` its singular values (descending, the
// nonzero ones), `run` the ADI run behind them (its column and residual histories).
HsvAccuracy estimate_hsv_accuracy(const Matrix& product, const Vector& sigma,
                                  const LowRankGramians& run);

// `rtmor hsv` has no cut: the σ it checks are the leading ones, σ_i >= kLeadingHsvRange·σ₁
// (the range an order is usually chosen from).
inline constexpr double kLeadingHsvRange = 1e-3;
Index leading_hsv_count(const Vector& sigma);

// The indices i < `checked` with relative_error(i) > kHsvResolution (empty when the path
// reports no estimate: the dense path).
std::vector<Index> unresolved_hsv(const Vector& relative_error, Index checked);

// The warning for them: each σ (1-based index, value, estimated relative error, at most five
// named) and what resolves them: a smaller --adi-tol than `adi_tolerance`, more
// --adi-max-iterations, or the dense path. `what` names the set checked ("kept", "leading").
ReductionNote unresolved_hsv_note(const Vector& sigma, const Vector& relative_error,
                                  const std::vector<Index>& unresolved, double adi_tolerance,
                                  const char* what);

}  // namespace rtmor
