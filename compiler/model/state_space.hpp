// The model value every pipeline stage passes along.
//
//   continuous (sample_time == 0):   x'(t)   = A x(t) + B u(t),   y(t) = C x(t) + D u(t)
//   discrete   (sample_time  > 0):   x[k+1]  = A x[k] + B u[k],   y[k] = C x[k] + D u[k]
//
// with n states, m inputs and p outputs: A is n x n, B n x m, C p x n, D p x m. Names are kept
// as the source wrote them (for reports); emit/ derives C++ identifiers from them.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "model/signal_units.hpp"

namespace rtmor {

using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Index = Eigen::Index;

// Where a model came from: enough to tell two inputs apart and to put in generated headers.
struct Provenance {
  std::string source_path;  // as the user gave it (never made absolute)
  std::string format;       // reader name, e.g. "matrix-market"
  std::string sha256;       // of the bytes read (all files of a folder or bundle, in a fixed order)
};

// The units the model was converted from, as far as they are known. Each signal's own unit is
// in input_units / output_units (model/signal_units.hpp).
struct Units {
  std::string time = "s";    // unit of t in the model's equations
  std::string length = "m";  // unit of lengths in the model's signals with a known unit
  std::string source;        // "default", "option", "adm UNITS", ...: why these are in force
};

struct StateSpace {
  Matrix A, B, C, D;
  double sample_time = 0.0;  // seconds; 0 means continuous time
  std::vector<std::string> state_names, input_names, output_names;
  // One per input (output), or empty when none is known (model/signal_units.hpp).
  std::vector<SignalUnit> input_units, output_units;
  Units units;
  Provenance provenance;

  Index states() const { return A.rows(); }
  Index inputs() const { return B.cols(); }
  Index outputs() const { return C.rows(); }
  bool is_discrete() const { return sample_time > 0.0; }
};

// Large models in descriptor form, E x' = A x + B u, y = C x + D u, with E and A sparse and
// B, C, D dense and thin. An empty E (0 x 0) stands for the identity.
struct SparseStateSpace {
  SparseMatrix E, A;
  Matrix B, C, D;
  double sample_time = 0.0;
  std::vector<std::string> state_names, input_names, output_names;
  // One per input (output), or empty when none is known (model/signal_units.hpp).
  std::vector<SignalUnit> input_units, output_units;
  Units units;
  Provenance provenance;

  Index states() const { return A.rows(); }
  Index inputs() const { return B.cols(); }
  Index outputs() const { return C.rows(); }
  bool is_discrete() const { return sample_time > 0.0; }
  bool has_identity_E() const { return E.rows() == 0; }
};

// Default names `prefix1 .. prefixN`.
std::vector<std::string> default_names(const std::string& prefix, Index count);

// Fills every empty name list of `model` with the defaults `x1..`, `u1..`, `y1..`.
void fill_default_names(StateSpace& model);
void fill_default_names(SparseStateSpace& model);

// What a model says about itself besides its matrices and states: period, signal names and
// units, unit provenance and source. Copied as one, so that no stage that builds a new model
// (the dense and sparse forms, a reduction) loses a part of it.
template <typename From, typename To>
void copy_description(const From& from, To& to) {
  to.sample_time = from.sample_time;
  to.input_names = from.input_names;
  to.output_names = from.output_names;
  to.input_units = from.input_units;
  to.output_units = from.output_units;
  to.units = from.units;
  to.provenance = from.provenance;
}

// Checks shapes, finiteness, names and signal units, and throws InputError at `source` naming
// the first offending element: "B is 3x1 but A is 4x4", "A(3,2) is NaN" (1-based indices),
// "input name 'f' appears twice", "2 output names for 3 outputs", "3 output units for 2
// outputs", "output 2 ('y2') has the unit 'furlong': unknown unit symbol 'furlong'".
void validate(const StateSpace& model, const std::string& source);
void validate(const SparseStateSpace& model, const std::string& source);

// The sparse model as a dense one: E^{-1}A, E^{-1}B (E the identity: A, B). E is inverted
// through an LU factorization with partial pivoting of E with its rows scaled by powers of 2
// (largest entry of each row in [1, 2); the model is unchanged by it, A's and B's rows scaled
// alike). When that LU's reciprocal condition estimate is below 2^-24 (E^{-1}A would be accurate
// to less than float's unit roundoff): a singular E of index 1 gives the model of order rank E
// with the same transfer function (model/algebraic_elimination.hpp: states xd1.., the algebraic
// part in D); a higher index, and an E that is nonsingular but that badly conditioned, are
// refused (InputError at the model's source, with E's numerical rank or condition).
StateSpace to_dense(const SparseStateSpace& model);

// The dense model in sparse form (E = I; exact zeros of A dropped).
SparseStateSpace to_sparse(const StateSpace& model);

}  // namespace rtmor
