// Which path a balanced truncation takes, dense or sparse, and why.
//
//   dense   reduce/dense_balancing.hpp: O(n³) time, O(n²) memory whatever the sparsity; every
//           HSV, the marginal and unstable part kept exactly, ‖G − Gr‖∞ measured.
//   sparse  reduce/sparse_balancing.hpp: low-rank ADI, one sparse factorization of A + pE per
//           shift; cheap when those factors stay sparse; asymptotically stable continuous-time
//           models with a nonsingular or structurally split index-1 E, the leading HSVs only.
//
// With ReductionPath::kAuto the choice weighs what each costs on this model:
//   - the dense path whenever it is affordable (at most kDenseBudgetSeconds by the estimate
//     t = kDenseSecondsPerCube·n³ and at most a quarter of the memory), since it resolves
//     everything; always for a discrete model, for spa, and for a singular E that is not
//     structurally split (model/algebraic_elimination.hpp: the sparse path takes index-1
//     models whose algebraic rows and columns of E are empty, the dense path any index 1);
//   - otherwise the cheaper one: the sparse estimate is kAdiStepsEstimate shifted
//     factorizations and solves, priced from the symbolic analysis of A + pE (flops and
//     factor size, reduce/shifted_solver.hpp), so a model that is sparse in name but fills in
//     completely (a dense 5000-state structure in coordinate form) goes dense, and a sparse
//     lattice of 6000 states goes sparse.
// `sparse_above` replaces the estimate by a size threshold. The constants were measured on this
// project's 2-core reference machine (docs/performance.md, "One reduction driver: what now
// reduces, and the path choice").
#pragma once

#include <string>

#include "model/state_space.hpp"
#include "reduce/reduction_options.hpp"

namespace rtmor {

inline constexpr double kDenseSecondsPerCube = 1.5e-9;  // rtmor reduce, n = 1000-2000
inline constexpr double kDenseBudgetSeconds = 30.0;
inline constexpr double kAdiStepsEstimate = 150.0;  // a lightly damped structure's typical run
// In the factorization's own flop count: CHOLMOD's is exact, UMFPACK's an upper bound (it
// assumes the worst pivoting). Calibrated on the 40 x 40 damped lattice (n = 3200, UMFPACK):
// `rtmor hsv --sparse` took 6.4 s for 139 shifts, where the estimate at 1e9/s said 53 s, an
// effective 8e9 estimated flops/s on this 2-core machine. 5e9 keeps a margin towards the dense
// path, which resolves everything.
inline constexpr double kSparseFlopsPerSecond = 5.0e9;

struct PathChoice {
  ReductionPath path = ReductionPath::kDense;  // never kAuto
  std::string reason;  // "n = 79841: dense ~8e5 s, 51 GB; sparse ~12 s (CHOLMOD factor ...)"

  bool sparse() const { return path == ReductionPath::kSparse; }
  const char* name() const { return sparse() ? "sparse" : "dense"; }  // the JSON "path" value
  // "sparse low-rank (n = 79841: ...)", for the text output.
  std::string description() const;
};

// Throws InputError (at the model) when the sparse path is forced on what it cannot do: a
// discrete model (its Lyapunov equations are the continuous ones), or spa, naming the way out.
PathChoice choose_reduction_path(const SparseStateSpace& model, const ReductionOptions& options);
// The same rules for a model held dense (E = I): the sparse estimate, when the dense path is
// over its budget, prices the factorization of A's nonzero pattern; nothing else is converted.
PathChoice choose_reduction_path(const StateSpace& model, const ReductionOptions& options);

}  // namespace rtmor
