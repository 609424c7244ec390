// Balanced truncation of a linear model, with its unstable and marginal part kept exactly.
//
// Purpose
//   Given G = (A, B, C, D), find Gr of order r with ‖G − Gr‖∞ small: split G = Gs + Gu
//   additively (Gs: the poles that are stable by the margin of analysis/poles.hpp; Gu: the
//   marginal and unstable ones), reduce Gs by balanced truncation and return Gr = Gsr + Gu.
//
// This header is the interface between the reduction stage and its users (CLI, compile).
#pragma once

#include <optional>
#include <string>

#include "analysis/poles.hpp"
#include "model/state_space.hpp"

namespace rtmor {

enum class TruncationMethod {
  kSquareRoot,            // "sr": balanced realization (Gramians of the result both diag(σ))
  kBalancingFree,         // "bfsr": balancing-free square root (Varga), better conditioned basis
  kSingularPerturbation,  // "spa": singular perturbation approximation, exact DC gain of Gs
};

// Exactly one of order, hsv_tolerance, error_budget is set.
struct ReductionOptions {
  TruncationMethod method = TruncationMethod::kBalancingFree;
  std::optional<Index> order;           // total order r, counting the kept unstable states
  std::optional<double> hsv_tolerance;  // keep σ_i > hsv_tolerance · σ_1
  std::optional<double> error_budget;   // smallest r with 2·Σ_{i>r} σ_i <= error_budget
  double stability_margin = kDefaultStabilityMargin;
};

struct ReductionResult {
  StateSpace reduced;         // order r = kept_unstable + stable order; names of G's inputs/outputs
  Index order = 0;            // states of `reduced`
  Index kept_unstable = 0;    // marginal and unstable states kept exactly
  Vector hsv;                 // Hankel singular values of the stable part, descending
  double error_bound = 0.0;   // 2·Σ of the discarded σ
  std::string notes;          // what was done that the user should know (e.g. order clipped)
};

ReductionResult reduce_balanced(const StateSpace& model, const ReductionOptions& options);

// Method names as the CLI and specs spell them: "sr", "bfsr", "spa".
TruncationMethod parse_truncation_method(const std::string& name);
std::string to_string(TruncationMethod method);

}  // namespace rtmor
