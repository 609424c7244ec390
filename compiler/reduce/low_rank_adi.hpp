// Low-rank ADI for the two Lyapunov equations of a sparse, asymptotically stable descriptor
// model E x' = A x + B u, y = C x:
//
//   controllability:  A X E^T + E X A^T + B B^T = 0,    X ≈ Zc Zc^T
//   observability:    A^T Y E + E^T Y A + C^T C = 0,    Y ≈ Zo Zo^T
//
// Method (G-LR-ADI in real arithmetic; Benner, Kürschner, Saak 2013, Algorithm 4)
//   W_0 = B, Z_0 = []. For each shift p_j in the open left half-plane:
//     V_j = (A + p_j E)^{-1} W_{j-1}
//     p_j real:    W_j = W_{j-1} − 2 p_j E V_j,   Z_j = [Z_{j-1}, sqrt(−2 p_j) V_j]
//     p_j complex (used with its conjugate p_{j+1} = conj(p_j), one complex solve for both):
//       γ = 2 sqrt(−Re p_j),  δ = Re p_j / Im p_j,
//       W_{j+1} = W_{j-1} + γ² E (Re V_j + δ Im V_j)
//       Z_{j+1} = [Z_{j-1}, γ (Re V_j + δ Im V_j), γ sqrt(δ² + 1) Im V_j]
//   The residual of X_j = Z_j Z_j^T is exactly the low-rank product W_j W_j^T, so the
//   relative residual ||W_j^T W_j||_2 / ||B^T B||_2 (an m x m eigenvalue problem) decides the
//   stopping, without ever forming an n x n matrix. The dual equation runs the same iteration
//   with (A^T, E^T, C^T). Both share the shifts (the two pencils have the same spectrum) and,
//   for a symmetric pencil, every factorization: the two right-hand sides are solved together.
//
// Shifts: an AdiShiftSource (reduce/adi_shift_source.hpp), chosen once per run from the options
//   and the pencil, hands out shifts: before the first step and whenever those it gave are used
//   up, from the latest iterate (residual factors and newest columns of Z); the iteration does
//   not know which strategy it runs. `auto` (default) takes `wachspress` for a symmetric pencil
//   whose Ritz values are all real (A = A^T, E = E^T > 0: heat-type and steel-profile models)
//   and `projection` otherwise (sets of Ritz values of the pencil projected onto the newest
//   columns of Z, which adapts to lightly damped structural spectra close to the imaginary axis).
//
// Column compression: Z is kept as a list of blocks; whenever it grows past a memory budget
//   (about 1 GiB per factor, so only for n in the 10^5..10^6 range), Z^T Z = V Λ V^T
//   (reduce/tall_matrices.hpp), Z ← Z V_r, keeping the eigenvalues λ_i >
//   max(compression_tolerance², 1e-14) · λ_1. The λ_i are the eigenvalues of X = Z Z^T, so this
//   changes X by at most that fraction of ||X||_2 (1e-14 by default), far below the ADI residual.
//   (A Householder QR of Z would resolve smaller singular values, but on a tall Z it costs ten
//   times as much and nothing here needs them.)
//
// References
//   P. Benner, P. Kürschner, J. Saak, "Efficient handling of complex shift parameters in the
//   low-rank ADI method", Numer. Algorithms 62(2), 2013.
//   P. Benner, P. Kürschner, J. Saak, "An improved numerical method for balanced truncation
//   for symmetric second-order systems", Math. Comput. Model. Dyn. Syst. 19(6), 2013.
//   J. Saak, M. Köhler, P. Benner, M-M.E.S.S. – the Matrix Equations Sparse Solvers library.
//
// Numerical aspects
//   Requires Λ(A, E) in the open left half-plane (or a SolveProjection onto the stable part):
//   with an unstable or marginal eigenvalue in play the residual stalls or grows. The iteration
//   stops with NumericalError (exit 3) and the residuals reached as soon as it diverges (a
//   residual above kDivergenceFactor times the smallest one so far), stagnates (the smallest
//   residual not halved over the last kStagnationWindow iterations), or reaches max_iterations.
//   A complex pair counts as two iterations (two shifts).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "reduce/adi_shift_source.hpp"
#include "reduce/shifted_solver.hpp"

namespace rtmor {

inline constexpr double kDivergenceFactor = 1e4;
inline constexpr Index kStagnationWindow = 100;

// What the progress callback sees after every ADI step.
struct AdiProgress {
  Index iteration = 0;                  // shifts used so far (a complex pair counts two)
  Complex shift{0.0, 0.0};              // the shift of this step
  double controllability_residual = 0;  // relative residual, NaN when not solved
  double observability_residual = 0;    // relative residual, NaN when not solved
  double elapsed_seconds = 0;
};

struct LowRankAdiOptions {
  double residual_tolerance = 1e-10;  // stop at ||W^T W|| <= tolerance · ||B^T B||
  Index max_iterations = 400;         // NumericalError beyond this many shifts
  AdiShiftStrategy shifts = AdiShiftStrategy::kAuto;
  PenzlShiftParameters penzl;
  // Wachspress: Arnoldi steps at each end of the spectrum for the spectral interval (the
  // extreme Ritz values converge first, and the interval is widened twofold anyway).
  Index spectral_bound_steps = 20;
  // Projection shifts per refill at most (Penzl's greedy selection among the Ritz values).
  Index projection_shift_count = 8;
  // Columns of Z kept before it is compressed during the iteration; 0: about 1 GiB per factor
  // (never fewer than 128 columns).
  Index factor_column_budget = 0;
  double compression_tolerance = 1e-7;  // relative to the largest singular value of Z
  // Solve a second-order pencil through its N x N matrix (reduce/second_order_pencil.hpp);
  // false: as the 2N pencil (tests and benchmarks of the structured solve).
  bool second_order_solves = true;
  std::function<void(const AdiProgress&)> progress;  // called after every step when set
};

struct LowRankFactor {
  Matrix Z;  // n x k, X ≈ Z Z^T; compressed only when over the memory budget (see above)
  Index iterations = 0;                  // shifts used until this equation converged
  double relative_residual = 0.0;        // ||W^T W|| / ||B^T B|| at the end
  std::vector<double> residual_history;  // after every step
  // Columns of Z after every step: Z.leftCols(column_history[j]) is the factor of iterate j + 1
  // (ADI only appends), which reduce/hsv_accuracy.hpp compares with the final one. 0 for the
  // steps before a compression, whose iterates are no longer a column prefix.
  std::vector<Index> column_history;
  Matrix residual_factor;  // W: the residual is exactly W W^T
};

struct LowRankGramians {
  LowRankFactor controllability;  // Zc
  LowRankFactor observability;    // Zo
  std::vector<Complex> shifts;    // every shift used, in order (pairs listed once)
  AdiShiftStrategy strategy = AdiShiftStrategy::kAuto;  // the one used (never kAuto)
  std::string factorizations;                           // ShiftedSolver statistics
  double seconds = 0.0;
};

// Applied to every solve V = (A + pE)⁻¹ W before V enters Z and the residual, to keep the
// iterates in the pencil's stable deflating subspace (reduce/marginal_subspaces.hpp);
// `transposed` for the dual equation's solves. Empty: none.
using SolveProjection = std::function<Matrix(const Matrix& solution, bool transposed)>;

// A low-rank ADI run of both equations that can be continued to a smaller tolerance from where
// it stopped, as the driver's accuracy check needs (reduce/balanced_truncation.cpp): the factors
// Z, the residual factors W and their histories, the shift source with the shifts it gave that
// are not used yet, and the solver's symbolic analyses are kept between calls, so
// iterate_to(t₂) after iterate_to(t₁) costs the steps from t₁ to t₂ only. The iterates are
// those of one run straight to t₂ as long as both equations are still active: an equation that
// reached t₁ first resumes where it stopped, while the uninterrupted run would have gone on
// with it. The shifts are those the source planned (Wachspress: the cycle for the first
// tolerance, cycled further), so the factors differ from a run straight to t₂ by round-off and
// by the shift order, and the HSVs by about the ADI accuracy (tests/sparse/test_low_rank_adi.cpp
// compares the two).
//
// A continued run that throws NumericalError (divergence, stagnation, max_iterations, counted
// over all calls together) restores the iterate it started from, so gramians() are then those
// of the last tolerance reached; when a column compression happened during it (factors over the
// memory budget), whose columns it overwrote, the latest iterate is kept instead (still
// consistent: its residual is exactly W Wᵀ).
class LowRankAdi {
 public:
  LowRankAdi(const SparseStateSpace& model, const LowRankAdiOptions& options,
             const SolveProjection& projection = {});
  ~LowRankAdi();
  LowRankAdi(const LowRankAdi&) = delete;
  LowRankAdi& operator=(const LowRankAdi&) = delete;

  // Iterates until both relative residuals are at most `tolerance` (options.residual_tolerance
  // only sets the Wachspress shifts' target); throws NumericalError as described above.
  void iterate_to(double tolerance);
  // The factors of the last tolerance reached (empty before the first call).
  const LowRankGramians& gramians() const { return result_; }
  LowRankGramians take_gramians() { return std::move(result_); }
  // Frees the solver's factorizations and the shift source; iterate_to fails after this.
  void release();

 private:
  struct State;
  void publish();
  std::unique_ptr<State> state_;
  LowRankGramians result_;
};

// Both Gramian factors of `model` (E empty = identity) at options.residual_tolerance, by one
// LowRankAdi run; throws NumericalError on no convergence.
LowRankGramians low_rank_gramians(const SparseStateSpace& model, const LowRankAdiOptions& options,
                                  const SolveProjection& projection = {});

// Z ← Z V_r with Z^T Z = V Λ V^T, keeping λ_i > max(tolerance², 1e-14)·λ_1: Z Z^T is preserved
// up to that fraction of its norm. Memory: one extra n x rank matrix.
Matrix compress_columns(Eigen::Ref<const Matrix> Z, double tolerance);

}  // namespace rtmor
