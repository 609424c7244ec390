// Where the low-rank ADI iteration's shifts come from (reduce/low_rank_adi.hpp): one object per
// run, chosen once from the options and the pencil, so the iteration does not know which
// strategy it runs. It asks for the first shifts before the first step and for more whenever
// those it was given are used up, showing the strategy the latest iterate.
//
// Strategies (AdiShiftStrategy)
//   wachspress  the optimal real shifts for the spectral interval of a symmetric definite pencil
//               (reduce/adi_shifts.hpp), one fixed set, cycled
//   penzl       Penzl's heuristic from Arnoldi Ritz values, one fixed set, cycled
//   projection  Ritz values of the pencil projected onto the newest ADI columns, a set of at most
//               projection_shift_count (Penzl's selection) each time the last set is used up;
//               the first set from span(W, A W)
//   residual    one shift (or pair) at a time, where the predicted next residual is smallest
//               (reduce/residual_shifts.hpp), from span(W, newest columns); the first from
//               span(W, A W). Experimental, library only (not a CLI choice): on the lightly
//               damped lattices it converges more slowly than projection (docs/performance.md,
//               issue 19 item 2)
//   auto        wachspress for a symmetric pencil whose Ritz values are all real (heat-type and
//               steel-profile models: optimal and cheap), projection otherwise
#pragma once

#include <memory>
#include <vector>

#include "reduce/adi_shifts.hpp"

namespace rtmor {

enum class AdiShiftStrategy { kAuto, kProjection, kPenzl, kWachspress, kResidual };

// "auto", "projection", "penzl", "wachspress", "residual".
const char* to_string(AdiShiftStrategy strategy);

// What a strategy sees of one Lyapunov equation that has not converged yet.
struct AdiIterate {
  const Matrix* residual_factor = nullptr;  // W: the residual is W W^T
  Matrix newest_columns;    // the latest columns of Z as the strategy asked (ColumnRequest)
  bool transposed = false;  // the dual equation (pencil (A^T, E^T))
};

// The columns of Z a strategy wants to see: at most `limit` of the newest, and with
// `unseen_only` none that an earlier call already saw.
struct ColumnRequest {
  Index limit = 0;
  bool unseen_only = false;
};

class AdiShiftSource {
 public:
  virtual ~AdiShiftSource() = default;
  virtual AdiShiftStrategy strategy() const = 0;  // never kAuto
  virtual ColumnRequest columns() const = 0;
  // Shifts in the open left half-plane (a pair listed once, Im p > 0), at least one. `initial`:
  // before the first step (newest_columns empty).
  virtual std::vector<Complex> next_shifts(const std::vector<AdiIterate>& active, bool initial) = 0;
};

struct LowRankAdiOptions;

// The source for `options.shifts`, resolving kAuto from the pencil. `shared_solver`: both
// equations run with the pencil itself (it is symmetric) and may be projected together.
// Throws NumericalError for wachspress on a pencil with complex Ritz values.
std::unique_ptr<AdiShiftSource> make_shift_source(ShiftedSolver& solver, const SparseMatrix& A,
                                                  const SparseMatrix& E,
                                                  const LowRankAdiOptions& options,
                                                  bool shared_solver);

}  // namespace rtmor
