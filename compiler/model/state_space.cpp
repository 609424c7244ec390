#include "model/state_space.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <Eigen/SparseLU>
#include <cmath>
#include <set>

#include "model/identifiers.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

std::string shape(Index rows, Index cols) {
  return fmt::format("{}x{}", rows, cols);
}

// Shape rules of §9.3 of adams-formats.md: n from A, m from B (or D), p from C (or D); the first
// inconsistent matrix is named with both shapes.
void check_shapes(Index a_rows, Index a_cols, Index b_rows, Index b_cols, Index c_rows,
                  Index c_cols, Index d_rows, Index d_cols, const std::string& source) {
  const SourceLocation where{source};
  if (a_rows != a_cols)
    throw InputError(where, "A is " + shape(a_rows, a_cols) + " but must be square");
  if (a_rows < 1)
    throw InputError(where, "A is empty; a model needs at least one state");
  const std::string a = shape(a_rows, a_cols);
  if (b_rows != a_rows)
    throw InputError(where, "B is " + shape(b_rows, b_cols) + " but A is " + a);
  if (c_cols != a_rows)
    throw InputError(where, "C is " + shape(c_rows, c_cols) + " but A is " + a);
  if (d_rows != c_rows || d_cols != b_cols) {
    throw InputError(where, "D is " + shape(d_rows, d_cols) + " but C is " + shape(c_rows, c_cols) +
                                " and B is " + shape(b_rows, b_cols) + " (D must be " +
                                shape(c_rows, b_cols) + ")");
  }
}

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
  check_shapes(model.A.rows(), model.A.cols(), model.B.rows(), model.B.cols(), model.C.rows(),
               model.C.cols(), model.D.rows(), model.D.cols(), source);
  check_finite(model.A, "A", source);
  check_finite(model.B, "B", source);
  check_finite(model.C, "C", source);
  check_finite(model.D, "D", source);
  check_common(model, source);
}

void validate(const SparseStateSpace& model, const std::string& source) {
  check_shapes(model.A.rows(), model.A.cols(), model.B.rows(), model.B.cols(), model.C.rows(),
               model.C.cols(), model.D.rows(), model.D.cols(), source);
  if (!model.has_identity_E() &&
      (model.E.rows() != model.A.rows() || model.E.cols() != model.A.cols())) {
    throw InputError({source}, "E is " + shape(model.E.rows(), model.E.cols()) + " but A is " +
                                   shape(model.A.rows(), model.A.cols()));
  }
  check_finite(model.E, "E", source);
  check_finite(model.A, "A", source);
  check_finite(model.B, "B", source);
  check_finite(model.C, "C", source);
  check_finite(model.D, "D", source);
  check_common(model, source);
}

StateSpace to_dense(const SparseStateSpace& model) {
  StateSpace dense;
  dense.A = Matrix(model.A);
  dense.B = model.B;
  if (!model.has_identity_E()) {
    const Eigen::PartialPivLU<Matrix> lu{Matrix(model.E)};
    dense.A = lu.solve(dense.A);
    dense.B = lu.solve(dense.B);
  }
  dense.C = model.C;
  dense.D = model.D;
  dense.sample_time = model.sample_time;
  dense.state_names = model.state_names;
  dense.input_names = model.input_names;
  dense.output_names = model.output_names;
  dense.units = model.units;
  dense.provenance = model.provenance;
  return dense;
}

}  // namespace rtmor
