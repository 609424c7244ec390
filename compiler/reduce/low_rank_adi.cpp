#include "reduce/low_rank_adi.hpp"

#include <fmt/core.h>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>

#include "reduce/tall_matrices.hpp"
#include "support/errors.hpp"

namespace rtmor {

namespace {

// Z may have more columns than this before it is compressed during the iteration: about
// 1 GiB of doubles per factor, and never fewer than 128 columns.
Index column_budget(Index n) {
  const Index one_gib_of_doubles = Index{1} << 27;
  return std::max<Index>(128, one_gib_of_doubles / std::max<Index>(n, 1));
}

double squared_norm2(const Matrix& w) {
  if (w.cols() == 0)
    return 0.0;
  const Matrix gram = gram_matrix(w);  // m x m: ||W^T W||_2 = λ_max(W^T W)
  Eigen::SelfAdjointEigenSolver<Matrix> eig(gram, Eigen::EigenvaluesOnly);
  return eig.eigenvalues().maxCoeff();
}

// The state of one of the (one or two) equations being solved.
//
// Z lives in one n x budget matrix allocated up front and filled from the left, so that it is
// never copied while it grows and the final factor is the same storage shrunk in place (a
// realloc): the pages of the columns not yet written are never touched and cost no memory.
struct Equation {
  ShiftedSolver* solver = nullptr;
  bool transposed = false;  // the dual equation of a non-symmetric pencil: (A^T, E^T)
  Matrix W;                 // residual factor
  Matrix store;             // Z = store.leftCols(columns)
  Index columns = 0;
  double rhs_norm = 0.0;  // ||B^T B||
  bool done = false;
  Index fresh_from = 0;  // first column since the shifts were last computed
  Index capacity = 0;    // columns of `store` while iterating (kept between runs)
  Index compressions = 0;
  LowRankFactor result;

  double relative_residual() const { return squared_norm2(W) / rhs_norm; }

  void append(const Matrix& block, double compression_tolerance) {
    if (columns + block.cols() > store.cols())
      make_room(block.cols(), compression_tolerance);
    store.middleCols(columns, block.cols()) = block;
    columns += block.cols();
  }

  // Compresses Z in place; when even the compressed Z leaves less than half the budget free,
  // the budget doubles (the only time the storage is copied).
  void make_room(Index incoming, double compression_tolerance) {
    const Matrix z = compress_columns(store.leftCols(columns), compression_tolerance);
    columns = z.cols();
    if (2 * (columns + incoming) > store.cols()) {
      store = Matrix(store.rows(), 2 * (columns + incoming));
      capacity = store.cols();
    }
    ++compressions;
    store.leftCols(columns) = z;
    fresh_from = columns;  // the compressed columns mix old and new ones: do not project on them
    std::fill(result.column_history.begin(), result.column_history.end(), Index{0});
  }

  // The newest columns of Z as a shift strategy asks for them.
  Matrix newest_columns(const ColumnRequest& request) const {
    const Index first = std::max(request.unseen_only ? fresh_from : Index{0},
                                 columns - std::min(request.limit, columns));
    return store.middleCols(first, columns - first);
  }

  // Between runs the factor is result.Z, exactly n x columns; a continued run takes it back.
  void put_back_factor() {
    result.Z = std::move(store);
    result.Z.conservativeResize(Eigen::NoChange, columns);  // same rows: shrinks in place
    result.residual_factor = W;
  }
  void take_back_factor() {
    store = std::move(result.Z);
    store.conservativeResize(Eigen::NoChange, capacity);  // a realloc: grows in place
  }

  // What a continued run that fails restores (reduce/low_rank_adi.hpp, LowRankAdi).
  struct Checkpoint {
    Matrix W;
    Index columns = 0, fresh_from = 0, history = 0, compressions = 0, iterations = 0;
    bool done = false;
    double relative_residual = 0.0;
  };
  Checkpoint checkpoint() const {
    return {W,
            columns,
            fresh_from,
            static_cast<Index>(result.residual_history.size()),
            compressions,
            result.iterations,
            done,
            result.relative_residual};
  }
  // False when a compression since the checkpoint has overwritten its columns.
  bool restore(const Checkpoint& c) {
    if (compressions != c.compressions)
      return false;
    W = c.W;
    columns = c.columns;
    fresh_from = c.fresh_from;
    result.residual_history.resize(static_cast<std::size_t>(c.history));
    result.column_history.resize(static_cast<std::size_t>(c.history));
    result.iterations = c.iterations;
    result.relative_residual = c.relative_residual;
    done = c.done;
    return true;
  }
};

// One ADI step with shift p for the equations in `active`, all with the pencil of `solver` or
// all (`transposed`) with its transpose: their right-hand sides are solved together.
void adi_step(ShiftedSolver& solver, Complex p, const std::vector<Equation*>& active,
              bool transposed, double compression_tolerance, const SolveProjection& projection) {
  Index total = 0;
  for (const Equation* eq : active)
    total += eq->W.cols();
  Matrix rhs(solver.size(), total);
  Index at = 0;
  for (const Equation* eq : active) {
    rhs.middleCols(at, eq->W.cols()) = eq->W;
    at += eq->W.cols();
  }
  if (p.imag() == 0.0) {
    const double shift = p.real();
    Matrix v = solver.solve(shift, rhs, transposed);
    if (projection)
      v = projection(v, transposed);
    const Matrix ev = solver.multiply_E(v, transposed);
    at = 0;
    for (Equation* eq : active) {
      const Index k = eq->W.cols();
      eq->W -= 2.0 * shift * ev.middleCols(at, k);
      eq->append(std::sqrt(-2.0 * shift) * v.middleCols(at, k), compression_tolerance);
      at += k;
    }
    return;
  }
  const ComplexMatrix v = solver.solve(p, rhs, transposed);
  const double gamma = 2.0 * std::sqrt(-p.real());
  const double delta = p.real() / p.imag();
  Matrix imag_part = v.imag();
  Matrix real_part = v.real();
  if (projection) {  // a real projector acts on both parts
    real_part = projection(real_part, transposed);
    imag_part = projection(imag_part, transposed);
  }
  real_part += delta * imag_part;
  const Matrix e_real = solver.multiply_E(real_part, transposed);
  at = 0;
  for (Equation* eq : active) {
    const Index k = eq->W.cols();
    eq->W += gamma * gamma * e_real.middleCols(at, k);
    Matrix block(eq->W.rows(), 2 * k);
    block.leftCols(k) = gamma * real_part.middleCols(at, k);
    block.rightCols(k) = gamma * std::sqrt(delta * delta + 1.0) * imag_part.middleCols(at, k);
    eq->append(block, compression_tolerance);
    at += k;
  }
}

[[noreturn]] void throw_not_converging(const std::vector<Equation*>& active, Index iteration,
                                       double tolerance, const char* what) {
  std::string reached;
  for (const Equation* eq : active) {
    const std::vector<double>& h = eq->result.residual_history;
    const double best = h.empty() ? 1.0 : *std::min_element(h.begin(), h.end());
    reached += fmt::format("{}{:.3g} (smallest {:.3g})", reached.empty() ? "" : ", ",
                           eq->relative_residual(), best);
  }
  throw NumericalError(fmt::format(
      "low-rank ADI {}: relative residual {} after {} iterations, tolerance {:.3g} (a "
      "marginal or unstable pole the sparse path did not split off, or a lightly damped model "
      "that needs more iterations or the dense path, --dense)",
      what, reached, iteration, tolerance));
}

// Diverging: the residual far above the smallest one reached. Stagnating: the smallest one not
// halved over the last kStagnationWindow steps. Either way more iterations will not help.
const char* lack_of_progress(const std::vector<double>& history) {
  if (history.empty())
    return nullptr;
  const double best = *std::min_element(history.begin(), history.end());
  if (history.back() > kDivergenceFactor * std::max(best, 1e-300))
    return "diverges";
  const auto window = static_cast<std::ptrdiff_t>(kStagnationWindow);
  if (static_cast<std::ptrdiff_t>(history.size()) > window) {
    const double before = *std::min_element(history.begin(), history.end() - window);
    if (!(best < 0.5 * before))
      return "stagnates";
  }
  return nullptr;
}

}  // namespace

// The iteration's state between runs: the equations (factors, residual factors, histories),
// the solver with its symbolic analyses and last factorization, the shift source and the
// shifts it gave that are not used yet.
struct LowRankAdi::State {
  std::unique_ptr<ShiftedSolver> solver;
  std::vector<Equation> equations;
  bool shared_solver = false;
  LowRankAdiOptions options;
  SolveProjection projection;
  std::unique_ptr<AdiShiftSource> source;
  std::deque<Complex> queue;
  Index iteration = 0;
  bool initial = true;
  std::vector<Complex> used_shifts;
  double seconds = 0.0;

  State(std::unique_ptr<ShiftedSolver> s, std::vector<Equation> eqs, bool shared,
        const SparseMatrix& A, const SparseMatrix& E, const LowRankAdiOptions& o, SolveProjection p)
      : solver(std::move(s)),
        equations(std::move(eqs)),
        shared_solver(shared),
        options(o),
        projection(std::move(p)) {
    const auto start = std::chrono::steady_clock::now();
    source = make_shift_source(*solver, A, E, options, shared_solver);
    for (Equation& eq : equations) {
      eq.rhs_norm = squared_norm2(eq.W);
      eq.capacity = options.factor_column_budget > 0
                        ? std::max(options.factor_column_budget, 2 * eq.W.cols())
                        : column_budget(eq.W.rows());
      eq.result.Z = Matrix(eq.W.rows(), 0);
      eq.result.residual_factor = eq.W;
      if (eq.rhs_norm == 0.0)  // B = 0: X = 0 solves the equation
        eq.result.relative_residual = 0.0;
    }
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  void refill() {
    std::vector<AdiIterate> view;
    for (const Equation& eq : equations) {
      if (eq.done)
        continue;
      AdiIterate iterate;
      iterate.residual_factor = &eq.W;
      iterate.transposed = eq.transposed;
      if (!initial)
        iterate.newest_columns = eq.newest_columns(source->columns());
      view.push_back(std::move(iterate));
    }
    const std::vector<Complex> shifts = source->next_shifts(view, initial);
    for (Equation& eq : equations)
      eq.fresh_from = eq.columns;
    queue.assign(shifts.begin(), shifts.end());
    initial = false;
  }

  // Iterates until every equation's relative residual is at most `tolerance`. Each call has
  // its own budget of options.max_iterations steps, as each rerun had before continuation
  // replaced it: a continuation to a tighter tolerance is no cheaper per digit.
  void run(double tolerance) {
    const auto start = std::chrono::steady_clock::now();
    const Index first_iteration = iteration;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (Equation& eq : equations) {
      eq.take_back_factor();
      const std::vector<double>& h = eq.result.residual_history;
      eq.done = eq.rhs_norm == 0.0 || (!h.empty() && h.back() <= tolerance);
    }
    while (true) {
      std::vector<Equation*> active;
      for (Equation& eq : equations)
        if (!eq.done)
          active.push_back(&eq);
      if (active.empty())
        break;
      if (queue.empty())
        refill();
      const Complex p = queue.front();
      const Index steps = p.imag() == 0.0 ? 1 : 2;
      if (iteration - first_iteration + steps > options.max_iterations)
        throw_not_converging(active, iteration, tolerance, "did not converge");
      queue.pop_front();
      if (shared_solver) {  // a symmetric pencil: one solve for both right-hand sides
        adi_step(*solver, p, active, false, options.compression_tolerance, projection);
      } else {  // the same factorization, solved with and transposed
        for (Equation* eq : active)
          adi_step(*solver, p, {eq}, eq->transposed, options.compression_tolerance, projection);
      }
      iteration += steps;
      used_shifts.push_back(p);

      for (Equation* eq : active) {
        const double residual = eq->relative_residual();
        eq->result.residual_history.push_back(residual);
        eq->result.column_history.push_back(eq->columns);
        if (residual <= tolerance) {
          eq->done = true;
          eq->result.iterations = iteration;
          eq->result.relative_residual = residual;
        }
      }
      for (const Equation* eq : active) {
        if (const char* what = eq->done ? nullptr : lack_of_progress(eq->result.residual_history))
          throw_not_converging(active, iteration, tolerance, what);
      }
      if (options.progress) {
        AdiProgress progress;
        progress.iteration = iteration;
        progress.shift = p;
        progress.controllability_residual =
            equations.size() > 0 && !equations[0].result.residual_history.empty()
                ? equations[0].result.residual_history.back()
                : nan;
        progress.observability_residual =
            equations.size() > 1 && !equations[1].result.residual_history.empty()
                ? equations[1].result.residual_history.back()
                : nan;
        progress.elapsed_seconds =
            seconds +
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        options.progress(progress);
      }
    }
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // Not compressed again at the end: the SVD of Zo^T E Zc that follows copes with dependent
    // columns at no loss of accuracy, where a compression would cost as much as the SVD and
    // drop the directions that resolve the smallest HSVs.
    for (Equation& eq : equations)
      eq.put_back_factor();
  }

  // run(), restoring the iterate it started from when it throws (see LowRankAdi).
  void run_or_restore(double tolerance) {
    std::vector<Equation::Checkpoint> saved;
    for (const Equation& eq : equations)
      saved.push_back(eq.checkpoint());
    const Index saved_iteration = iteration;
    const std::deque<Complex> saved_queue = queue;
    const std::size_t saved_shifts = used_shifts.size();
    try {
      run(tolerance);
    } catch (const NumericalError&) {
      bool restored = true;
      for (std::size_t k = 0; k < equations.size(); ++k)
        restored = equations[k].restore(saved[k]) && restored;
      if (restored) {
        iteration = saved_iteration;
        queue = saved_queue;
        used_shifts.resize(saved_shifts);
      }
      for (Equation& eq : equations)
        eq.put_back_factor();
      throw;
    }
  }
};

Matrix compress_columns(Eigen::Ref<const Matrix> Z, double tolerance) {
  if (Z.cols() == 0)
    return Matrix(Z.rows(), 0);
  return tall_product(Z, gram_range(Z, tolerance * tolerance).V);
}

LowRankAdi::LowRankAdi(const SparseStateSpace& model, const LowRankAdiOptions& options,
                       const SolveProjection& projection) {
  // One solver for both equations: the dual one uses the transposed solves of the same
  // factorizations (every shift is factored once).
  auto solver = std::make_unique<ShiftedSolver>(
      model.A, model.E, false,
      options.second_order_solves ? PencilStructure::kDetect : PencilStructure::kGeneral);
  std::vector<Equation> equations(2);
  equations[0].solver = solver.get();
  equations[0].W = model.B;
  equations[1].solver = solver.get();
  equations[1].transposed = !solver->symmetric();
  equations[1].W = model.C.transpose();
  const bool shared = solver->symmetric();
  state_ = std::make_unique<State>(std::move(solver), std::move(equations), shared, model.A,
                                   model.E, options, projection);
  publish();
}

LowRankAdi::~LowRankAdi() = default;

void LowRankAdi::iterate_to(double tolerance) {
  if (!state_)
    throw NumericalError("internal: low-rank ADI continued after release()");
  // Between runs the factors are the published result's; the run takes them back.
  state_->equations[0].result = std::move(result_.controllability);
  state_->equations[1].result = std::move(result_.observability);
  try {
    state_->run_or_restore(tolerance);
  } catch (const NumericalError&) {
    publish();
    throw;
  }
  publish();
}

void LowRankAdi::publish() {
  State& s = *state_;
  result_.controllability = std::move(s.equations[0].result);
  result_.observability = std::move(s.equations[1].result);
  result_.shifts = s.used_shifts;
  result_.strategy = s.source->strategy();
  result_.factorizations = s.solver->statistics();
  result_.seconds = s.seconds;
}

void LowRankAdi::release() {
  state_.reset();
}

LowRankGramians low_rank_gramians(const SparseStateSpace& model, const LowRankAdiOptions& options,
                                  const SolveProjection& projection) {
  LowRankAdi run(model, options, projection);
  run.iterate_to(options.residual_tolerance);
  return run.take_gramians();
}

}  // namespace rtmor
