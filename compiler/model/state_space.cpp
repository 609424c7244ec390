#include "model/state_space.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SparseLU>
#include <cmath>
#include <limits>
#include <set>

#include "analysis/reciprocal_condition.hpp"
#include "model/algebraic_elimination.hpp"
#include "model/identifiers.hpp"
#include "model/shape_rules.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

void check_finite(const Matrix& m, const char* name, const std::string& source) {
  for (Index j = 0; j < m.cols(); ++j) {
    for (Index i = 0; i < m.rows(); ++i) {
      const double v = m(i, j);
      if (!std::isfinite(v)) {
        throw InputError({source}, fmt::format("{}({},{}) is {}", name, i + 1, j + 1,
                                               std::isnan(v) ? "NaN" : (v > 0 ? "Inf" : "-Inf")));
      }
    }
  }
}

void check_finite(const SparseMatrix& m, const char* name, const std::string& source) {
  for (int k = 0; k < m.outerSize(); ++k) {
    for (SparseMatrix::InnerIterator it(m, k); it; ++it) {
      if (!std::isfinite(it.value())) {
        throw InputError({source}, fmt::format("{}({},{}) is {}", name, it.row() + 1, it.col() + 1,
                                               std::isnan(it.value()) ? "NaN" : "Inf"));
      }
    }
  }
}

void check_names(const std::vector<std::string>& names, Index count, const char* kind,
                 const char* kind_plural, const std::string& source) {
  if (static_cast<Index>(names.size()) != count) {
    throw InputError({source},
                     fmt::format("{} {} names for {} {}", names.size(), kind, count, kind_plural));
  }
  std::set<std::string> seen;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    if (name.empty())
      throw InputError({source}, fmt::format("an {} name is empty", kind));
    // Names travel into JSON, YAML, MATLAB scripts and generated code: refused here, once,
    // rather than escaped (or replaced by U+FFFD) differently by each of them.
    if (const auto problem = signal_name_problem(name)) {
      throw InputError({source}, fmt::format("{} name {} ('{}') is not UTF-8 text without control "
                                             "characters: {}",
                                             kind, i + 1, printable_name(name), *problem));
    }
    if (!seen.insert(name).second) {
      throw InputError({source}, fmt::format("{} name '{}' appears twice", kind, name));
    }
  }
}

// Empty (all unknown) or one per signal, each known unit in the grammar of
// model/physical_units.hpp.
void check_units(const std::vector<SignalUnit>& units, const std::vector<std::string>& names,
                 const char* kind, const std::string& source) {
  if (units.empty())
    return;
  if (units.size() != names.size()) {
    throw InputError({source},
                     fmt::format("{} {} units for {} {}s", units.size(), kind, names.size(), kind));
  }
  for (std::size_t i = 0; i < units.size(); ++i) {
    std::string problem;
    if (units[i].known() && !parse_unit(units[i].unit, &problem)) {
      throw InputError({source}, fmt::format("{} {} ('{}') has the unit '{}': {}", kind, i + 1,
                                             names[i], units[i].unit, problem));
    }
  }
}

template <typename Model>
void check_common(const Model& model, const std::string& source) {
  if (!(model.sample_time >= 0.0) || !std::isfinite(model.sample_time)) {
    throw InputError({source}, fmt::format("sample time is {} but must be a finite number >= 0 "
                                           "(0 for continuous time)",
                                           model.sample_time));
  }
  check_names(model.state_names, model.states(), "state", "states", source);
  check_names(model.input_names, model.inputs(), "input", "inputs", source);
  check_names(model.output_names, model.outputs(), "output", "outputs", source);
  check_units(model.input_units, model.input_names, "input", source);
  check_units(model.output_units, model.output_names, "output", source);
}

}  // namespace

std::vector<std::string> default_names(const std::string& prefix, Index count) {
  std::vector<std::string> names;
  names.reserve(static_cast<std::size_t>(count));
  for (Index i = 1; i <= count; ++i)
    names.push_back(prefix + std::to_string(i));
  return names;
}

template <typename Model>
static void fill_names(Model& model) {
  if (model.state_names.empty())
    model.state_names = default_names("x", model.states());
  if (model.input_names.empty())
    model.input_names = default_names("u", model.inputs());
  if (model.output_names.empty())
    model.output_names = default_names("y", model.outputs());
}

void fill_default_names(StateSpace& model) {
  fill_names(model);
}
void fill_default_names(SparseStateSpace& model) {
  fill_names(model);
}

void validate(const StateSpace& model, const std::string& source) {
  validate_shapes(model.A.rows(), model.A.cols(), model.B.rows(), model.B.cols(), model.C.rows(),
                  model.C.cols(), model.D.rows(), model.D.cols(), source);
  check_finite(model.A, "A", source);
  check_finite(model.B, "B", source);
  check_finite(model.C, "C", source);
  check_finite(model.D, "D", source);
  check_common(model, source);
}

void validate(const SparseStateSpace& model, const std::string& source) {
  validate_shapes(model.A.rows(), model.A.cols(), model.B.rows(), model.B.cols(), model.C.rows(),
                  model.C.cols(), model.D.rows(), model.D.cols(), source);
  if (!model.has_identity_E() &&
      (model.E.rows() != model.A.rows() || model.E.cols() != model.A.cols())) {
    throw InputError({source}, "E is " + shape_text(model.E.rows(), model.E.cols()) + " but A is " +
                                   shape_text(model.A.rows(), model.A.cols()));
  }
  check_finite(model.E, "E", source);
  check_finite(model.A, "A", source);
  check_finite(model.B, "B", source);
  check_finite(model.C, "C", source);
  check_finite(model.D, "D", source);
  check_common(model, source);
}

namespace {

// The limit on the reciprocal condition number of the row-equilibrated E (model/state_space.hpp).
constexpr double kMinRcondE = 0x1p-24;

// E with each row scaled by a power of 2 that brings its largest entry into [1, 2): E x' = A x +
// B u holds row by row, so the same scaling of A and B leaves the model unchanged (exactly, being
// radix 2), and a mass matrix that is badly scaled only by its units (a rotational inertia of
// 1e-6 kg m^2 beside a mass of 100 kg) is not mistaken for a badly conditioned one.
Vector row_equilibration(const Matrix& E) {
  Vector scale(E.rows());
  for (Index i = 0; i < E.rows(); ++i) {
    const double largest = E.row(i).cwiseAbs().maxCoeff();
    scale(i) = largest > 0.0 ? std::exp2(-std::floor(std::log2(largest))) : 1.0;
  }
  return scale;
}

[[noreturn]] void refuse_E(const Matrix& scaled_E, double rcond, const std::string& source) {
  const Index n = scaled_E.rows();
  // A rank-revealing factorization tells a singular E (algebraic constraints, massless degrees of
  // freedom) from one that is merely too badly conditioned; it runs only on this failure path.
  const Eigen::ColPivHouseholderQR<Matrix> qr(scaled_E);
  const Index rank = qr.rank();
  const std::string dense_commands =
      "the dense commands (info, convert, discretize, compile, compare; hsv and reduce on the "
      "dense path) work with E^-1 A and E^-1 B, or with an index-1 model of order rank E when E "
      "is singular";
  if (rank < n) {
    throw InputError({source}, fmt::format("E is singular (numerical rank {} of {}): {}", rank, n,
                                           dense_commands));
  }
  throw InputError(
      {source}, fmt::format("E is too badly conditioned to invert (reciprocal condition "
                            "number {:.2e} after row scaling, limit {:.2e}: E^-1 A would be "
                            "accurate to about {:.0e} only): {}",
                            rcond, kMinRcondE, std::numeric_limits<double>::epsilon() / 2.0 / rcond,
                            dense_commands));
}

}  // namespace

StateSpace to_dense(const SparseStateSpace& model) {
  StateSpace dense;
  dense.A = Matrix(model.A);
  dense.B = model.B;
  if (!model.has_identity_E()) {
    const Matrix E(model.E);
    const Vector scale = row_equilibration(E);
    const Matrix scaled_E = scale.asDiagonal() * E;
    const Eigen::PartialPivLU<Matrix> lu{scaled_E};
    const double rcond = reciprocal_condition(lu);
    if (!(rcond >= kMinRcondE)) {
      // Singular (rank below n): an index-1 pencil is eliminated to order rank E; merely badly
      // conditioned: refused, since E^-1 A would be inaccurate.
      AlgebraicElimination reduced = eliminate_algebraic_part(
          scaled_E, scale.asDiagonal() * dense.A, scale.asDiagonal() * dense.B, model.C, model.D,
          model.provenance.source_path);
      if (reduced.algebraic == 0)
        refuse_E(scaled_E, rcond, model.provenance.source_path);
      copy_description(model, reduced.model);  // its states are new: xd1..
      return reduced.model;
    }
    dense.A = lu.solve(scale.asDiagonal() * dense.A);
    dense.B = dense.B.cols() == 0 ? dense.B : Matrix(lu.solve(scale.asDiagonal() * dense.B));
  }
  dense.C = model.C;
  dense.D = model.D;
  dense.state_names = model.state_names;
  copy_description(model, dense);
  return dense;
}

SparseStateSpace to_sparse(const StateSpace& dense) {
  SparseStateSpace model;
  model.A = dense.A.sparseView();
  model.B = dense.B;
  model.C = dense.C;
  model.D = dense.D;
  model.state_names = dense.state_names;
  copy_description(dense, model);
  return model;
}

}  // namespace rtmor
