#include "reduce/adi_shift_source.hpp"

#include <cmath>
#include <limits>
#include <utility>

#include "reduce/low_rank_adi.hpp"
#include "reduce/residual_shifts.hpp"
#include "reduce/tall_matrices.hpp"
#include "support/errors.hpp"

namespace rtmor {

namespace {

// Wachspress shifts (reduce/adi_shifts.hpp) for the interval spanned by the pencil's Ritz
// values, when they are all real (a symmetric definite pencil); empty otherwise. The Ritz
// values bound the spectrum from inside, so the interval is widened by kWachspressMargin at
// both ends (which costs only a few shifts: J grows with ln(b/a)). The contraction target
// sqrt(tolerance) makes the residual W W^T, quadratic in the contraction, about the tolerance.
constexpr double kWachspressMargin = 2.0;

std::vector<Complex> real_spectrum_shifts(ShiftedSolver& solver, const SparseMatrix& A,
                                          const SparseMatrix& E, const LowRankAdiOptions& options) {
  double a = std::numeric_limits<double>::infinity(), b = 0.0;
  PenzlShiftParameters steps;
  steps.arnoldi_steps = options.spectral_bound_steps;
  steps.inverse_steps = options.spectral_bound_steps;
  for (const Complex r : pencil_ritz_values(solver, A, E, steps)) {
    if (std::abs(r.imag()) > 1e-8 * std::abs(r))
      return {};
    a = std::min(a, -r.real());
    b = std::max(b, -r.real());
  }
  std::vector<Complex> shifts;
  for (const double p : wachspress_shifts(a / kWachspressMargin, b * kWachspressMargin,
                                          std::sqrt(options.residual_tolerance)))
    shifts.emplace_back(p, 0.0);
  return shifts;
}

// [W, A W]: the first projection space. span(W) alone can miss the dynamics entirely (for a
// structural model with C^T = [c; 0], (C^T)^T A C^T = 0 projects A onto a zero eigenvalue).
Matrix with_image(const ShiftedSolver& solver, const Matrix& w, bool transposed) {
  Matrix both(w.rows(), 2 * w.cols());
  both.leftCols(w.cols()) = w;
  both.rightCols(w.cols()) = solver.multiply_A(w, transposed);
  return both;
}

Matrix concatenate(const std::vector<Matrix>& blocks, Index rows) {
  Index cols = 0;
  for (const Matrix& b : blocks)
    cols += b.cols();
  Matrix z(rows, cols);
  Index at = 0;
  for (const Matrix& b : blocks) {
    z.middleCols(at, b.cols()) = b;
    at += b.cols();
  }
  return z;
}

// Penzl and Wachspress: one set computed up front, handed out again each time it is used up.
class CyclicShifts final : public AdiShiftSource {
 public:
  CyclicShifts(AdiShiftStrategy strategy, std::vector<Complex> cycle)
      : strategy_(strategy), cycle_(std::move(cycle)) {}
  AdiShiftStrategy strategy() const override { return strategy_; }
  ColumnRequest columns() const override { return {}; }
  std::vector<Complex> next_shifts(const std::vector<AdiIterate>&, bool) override { return cycle_; }

 private:
  AdiShiftStrategy strategy_;
  std::vector<Complex> cycle_;
};

// Projection shifts from each active equation's newest unseen columns (or span(W, A W) for the
// first set); for a shared symmetric pencil the columns are projected together.
class ProjectionShifts final : public AdiShiftSource {
 public:
  static constexpr Index kColumns = 60;

  ProjectionShifts(const ShiftedSolver& solver, bool shared, Index count)
      : solver_(solver), shared_(shared), count_(count) {}
  AdiShiftStrategy strategy() const override { return AdiShiftStrategy::kProjection; }
  ColumnRequest columns() const override { return {kColumns, true}; }

  std::vector<Complex> next_shifts(const std::vector<AdiIterate>& active, bool initial) override {
    std::vector<Complex> fresh;
    const auto add = [&](const Matrix& columns, bool transposed) {
      for (const Complex s : projection_shifts(solver_, columns, transposed))
        fresh.push_back(s);
    };
    const auto space = [&](const AdiIterate& eq) {
      return initial ? with_image(solver_, *eq.residual_factor, eq.transposed) : eq.newest_columns;
    };
    if (shared_) {
      std::vector<Matrix> parts;
      for (const AdiIterate& eq : active)
        parts.push_back(space(eq));
      Matrix stacked = concatenate(parts, solver_.size());
      if (stacked.cols() > kColumns)
        stacked = Matrix(stacked.rightCols(kColumns));
      add(stacked, false);
    } else {
      for (const AdiIterate& eq : active)
        add(space(eq), eq.transposed);
    }
    if (static_cast<Index>(fresh.size()) > count_)
      fresh = select_shifts(fresh, count_);
    return fresh;
  }

 private:
  const ShiftedSolver& solver_;
  bool shared_;
  Index count_;
};

// Residual-minimizing shifts, one per call, from span(W, newest columns) of every active
// equation (span(W, A W) before the first step).
class ResidualShifts final : public AdiShiftSource {
 public:
  explicit ResidualShifts(const ShiftedSolver& solver) : solver_(solver) {}
  AdiShiftStrategy strategy() const override { return AdiShiftStrategy::kResidual; }
  ColumnRequest columns() const override { return {kBasisColumns, false}; }

  std::vector<Complex> next_shifts(const std::vector<AdiIterate>& active, bool initial) override {
    std::vector<ProjectedResidual> models;
    for (const AdiIterate& eq : active) {
      const Matrix& w = *eq.residual_factor;
      models.push_back(project_residual(
          solver_, w, initial ? solver_.multiply_A(w, eq.transposed) : eq.newest_columns,
          eq.transposed));
    }
    return {residual_minimizing_shift(models)};
  }

 private:
  // The newest columns of Z the residual is projected with, besides W (32, 96 and 200 gave
  // the same poor convergence on the lightly damped lattice, see the header).
  static constexpr Index kBasisColumns = 32;
  const ShiftedSolver& solver_;
};

}  // namespace

const char* to_string(AdiShiftStrategy strategy) {
  switch (strategy) {
    case AdiShiftStrategy::kAuto:
      return "auto";
    case AdiShiftStrategy::kProjection:
      return "projection";
    case AdiShiftStrategy::kPenzl:
      return "penzl";
    case AdiShiftStrategy::kWachspress:
      return "wachspress";
    case AdiShiftStrategy::kResidual:
      return "residual";
  }
  return "auto";
}

std::unique_ptr<AdiShiftSource> make_shift_source(ShiftedSolver& solver, const SparseMatrix& A,
                                                  const SparseMatrix& E,
                                                  const LowRankAdiOptions& options,
                                                  bool shared_solver) {
  switch (options.shifts) {
    case AdiShiftStrategy::kAuto:
      if (shared_solver && solver.symmetric()) {
        std::vector<Complex> cycle = real_spectrum_shifts(solver, A, E, options);
        if (!cycle.empty())
          return std::make_unique<CyclicShifts>(AdiShiftStrategy::kWachspress, std::move(cycle));
      }
      return std::make_unique<ProjectionShifts>(solver, shared_solver,
                                                options.projection_shift_count);
    case AdiShiftStrategy::kWachspress: {
      std::vector<Complex> cycle = real_spectrum_shifts(solver, A, E, options);
      if (cycle.empty())
        throw NumericalError(
            "Wachspress shifts need a real spectrum, but the pencil has complex Ritz values; "
            "use the residual, projection or penzl shifts");
      return std::make_unique<CyclicShifts>(AdiShiftStrategy::kWachspress, std::move(cycle));
    }
    case AdiShiftStrategy::kPenzl:
      return std::make_unique<CyclicShifts>(AdiShiftStrategy::kPenzl,
                                            penzl_shifts(solver, A, E, options.penzl));
    case AdiShiftStrategy::kProjection:
      return std::make_unique<ProjectionShifts>(solver, shared_solver,
                                                options.projection_shift_count);
    case AdiShiftStrategy::kResidual:
      return std::make_unique<ResidualShifts>(solver);
  }
  throw NumericalError("unknown ADI shift strategy");
}

}  // namespace rtmor
