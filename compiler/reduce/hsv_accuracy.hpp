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
//   final one (usually the one before the last step). The σ_i of the iterates grow towards the
//   limit (X_j ⪯ X_{j+1} ⪯ X), so the change c_i = |σ_i − σ_i'| / σ_i since then is the part of
//   the earlier iterate's error that the last steps removed. Assuming the error of σ_i falls in
//   proportion to the residual (first order: X − X_j solves the Lyapunov equation whose right
//   side is the residual), the error left is c_i / (q − 1), q the residual reduction since the
//   earlier iterate (the smaller of the two factors'), as long as c_i <= kExtrapolatedChange
//   (1e-2); a larger change says σ_i is still forming (the first order does not hold: on a
//   10 x 100 heat lattice with k0 = 1e3 the last step cut the residual 4947 times while σ₁ was
//   still 2 % low), and c_i itself is the estimate. The extrapolation is what makes the
//   estimate sharp enough for easy models: the plain change c_i (the estimate before) was 10² to
//   10⁵ times the actual error there, and every one of them was rerun. Now a 20 x 40 heat lattice
//   with four inputs and four outputs interleaved and the damped 15 x 10 structural lattice are
//   not rerun (estimates <= 1e-7); rail_1357 still is, once, at 1e-12 (its σ₃ estimated 1.6e-6
//   at 1e-10 against an actual 9.8e-8), and so is the 20 x 40 lattice with one input and one
//   output (σ₆ still moving 2e-2 in the last step, actual error 2e-7).
//   The first-order rule assumes the error of σ_i falls as fast as the residual. Where it falls
//   slower the rule is optimistic: continued ADI on the far-apart 10 x 50 heat lattice at 1e-14
//   estimated σ₁ 1.8e-8 against an actual 2.3e-8, and σ₅ 8.8e-7 against 1.3e-6 (resolved by
//   the estimate, not in fact). So the rate is measured, not assumed, where the factors have a
//   second earlier iterate, that of a hundred times the final residual (reduction q'): with
//   e(R) ∝ R^a, the two changes c_i, c_i' fix a (c_i' / c_i = (q'^a − 1)/(q^a − 1)), and the
//   error left is c_i / (q^a − 1). Only a < 1 is used (a larger rate keeps the first-order
//   estimate, which is then pessimistic), with a floor kSmallestHsvRateExponent for σ that have
//   stalled, and only where σ_i changed by at most kExtrapolatedChange since the far iterate
//   too (where it was still forming there, the power law does not reach back that far: one run
//   at 1e-14 on that lattice, whose far iterate is 4e5 times the final residual, would fit
//   a = 0.8 from σ₃..σ₆ changes of 1.5e-2 to 5.6e-2 and warn about σ known to be within 3.3e-7).
//   On that lattice's continued run a came out about 0.5, and the estimates 4 to 5 times the
//   errors.
//   A σ_i absent from the earlier iterate, or an earlier iterate that is the start, gives 1.
//
// Numerical aspects
//   An estimate, not a bound. Measured against the dense path (tests/sparse/
//   test_hsv_accuracy.cpp, docs/performance.md), at --adi-tol 1e-10: where the leading σ
//   converge late (inputs and outputs far apart: the last small shifts bring most of σ₁) the
//   estimate of σ₁ is 3 to 400 times its error (10 x 50 heat lattice, k0 = 1e3: 3.3e-4 against
//   1.0e-4; 20 x 50, k0 = 3e3: 0.41 against 1.1e-3); on easy models 1 to 30 times; where the σ
//   stall while the residual still falls it is below the error (σ₅ of a 4 x 100 heat lattice:
//   1.2e-9 against 2.2e-6, not warned). Near the round-off level of M (about ε·‖Zo‖·‖E Zc‖) the
//   σ of every iterate are noise (σ₁ of a stiffly grounded 2 x 300 heat chain, 10⁶ times too
//   small at every tolerance: estimate 0.97, warned). After a column compression (only factors
//   of more than about 1 GiB) the earlier iterates are no longer prefixes: the estimate says 1.
#pragma once

#include <vector>

#include "reduce/low_rank_adi.hpp"
#include "reduce/reduction_notes.hpp"

namespace rtmor {

// Residual reduction between the iterates compared.
inline constexpr double kResidualStep = 10.0;
// The largest change c_i that is extrapolated (divided by q − 1); above it σ_i is still forming
// and the change itself is the estimate.
inline constexpr double kExtrapolatedChange = 1e-2;
// The smallest rate exponent a fitted (e(R) ∝ R^a): below it the σ have stalled and the
// estimate, c_i / (q^a − 1), would grow without bound; at a = 0.1 and q = 10 it is 3.9 c_i.
inline constexpr double kSmallestHsvRateExponent = 0.1;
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

// What the warning proposes: the user's own --adi-tol made smaller (or left out, so that the
// driver tightens it); a larger --adi-max-iterations where a rerun stopped there; the dense path
// where ADI reached the tightest tolerance and they are still unresolved.
enum class HsvRemedy { kSmallerGivenTolerance, kMoreIterations, kDensePath };

// The warning for them: each σ (1-based index, value, estimated relative error, at most five
// named), the --adi-tol of the run, and the remedy. `what` names the set checked ("kept",
// "leading").
ReductionNote unresolved_hsv_note(const Vector& sigma, const Vector& relative_error,
                                  const std::vector<Index>& unresolved, double adi_tolerance,
                                  const char* what, HsvRemedy remedy);

}  // namespace rtmor
