// to_dense of a descriptor model E x' = A x + B u (issue 17, item 9; issue 18, item 3): E^-1 A
// and E^-1 B when E is safely invertible, the index-1 elimination when E is singular, an
// InputError naming the model otherwise. Before, a singular E gave "A(1,1) is NaN" about the
// output folder (or none at all for info).
//
// Independent checks: a diagonal E gives the exact row divisions, a full E the residual
// E (E^-1 A) - A at round-off; an eliminated model the pencil's own response C (sE-A)^-1 B + D.
#include <doctest/doctest.h>

#include <Eigen/LU>

#include <algorithm>
#include <complex>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "model/state_space.hpp"
#include "support/error_message.hpp"
#include "support/errors.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using namespace rtmor;
using rtmor::test::contains;

namespace {

SparseStateSpace descriptor(const Matrix& E, const Matrix& A, const Matrix& B) {
  SparseStateSpace model;
  model.E = E.sparseView();
  model.A = A.sparseView();
  model.B = B;
  model.C = Matrix::Ones(1, A.rows());
  model.D = Matrix::Zero(1, B.cols());
  model.provenance.source_path = "plant";
  fill_default_names(model);
  return model;
}

std::string input_error_of(const SparseStateSpace& model) {
  return test::error_message<InputError>([&] { to_dense(model); });
}

}  // namespace

TEST_CASE(
    "a nonsingular E is inverted: exact for a badly scaled diagonal, round-off for a full one") {
  // A rotational inertia of 1e-6 next to a mass of 100: cond(E) = 1e8, yet each row is one
  // division, which the row scaling makes exact.
  Matrix E(2, 2), A(2, 2), B(2, 1);
  E << 1e-6, 0.0, 0.0, 100.0;
  A << -3.0, 1.0, 2.0, -5.0;
  B << 1.0, 7.0;
  const StateSpace d = to_dense(descriptor(E, A, B));
  for (Index i = 0; i < 2; ++i) {
    for (Index j = 0; j < 2; ++j)
      CHECK(d.A(i, j) == doctest::Approx(A(i, j) / E(i, i)).epsilon(1e-15));
    CHECK(d.B(i, 0) == doctest::Approx(B(i, 0) / E(i, i)).epsilon(1e-15));
  }
  Matrix full(3, 3), A3(3, 3), B3(3, 2);
  full << 4.0, 1.0, 0.0, 1.0, 3.0, 1.0, 0.0, 1.0, 2.0;
  A3 << -1.0, 0.5, 0.0, 0.2, -2.0, 0.1, 0.0, 0.3, -4.0;
  B3 << 1.0, 0.0, 0.0, 1.0, 1.0, 1.0;
  const StateSpace f = to_dense(descriptor(full, A3, B3));
  CHECK((full * f.A - A3).cwiseAbs().maxCoeff() <= 1e-14);
  CHECK((full * f.B - B3).cwiseAbs().maxCoeff() <= 1e-14);
}

// C (sE − A)⁻¹ B + D evaluated on the pencil itself, the reference for an elimination.
Eigen::MatrixXcd pencil_response(const SparseStateSpace& g, std::complex<double> s) {
  const Eigen::MatrixXcd M =
      s * Matrix(g.E).cast<std::complex<double>>() - Matrix(g.A).cast<std::complex<double>>();
  return g.C.cast<std::complex<double>>() *
             M.partialPivLu().solve(g.B.cast<std::complex<double>>()) +
         g.D.cast<std::complex<double>>();
}

Eigen::MatrixXcd state_space_response(const StateSpace& g, std::complex<double> s) {
  Eigen::MatrixXcd M = -g.A.cast<std::complex<double>>();
  M.diagonal().array() += s;
  return g.C.cast<std::complex<double>>() *
             M.partialPivLu().solve(g.B.cast<std::complex<double>>()) +
         g.D.cast<std::complex<double>>();
}

double worst_relative_mismatch(const SparseStateSpace& g, const StateSpace& d) {
  double worst = 0.0;
  for (const double w : {0.0, 0.3, 1.0, 7.0, 100.0}) {
    const std::complex<double> s(0.0, w);
    const Eigen::MatrixXcd reference = pencil_response(g, s);
    worst = std::max(worst, (state_space_response(d, s) - reference).norm() / reference.norm());
  }
  return worst;
}

TEST_CASE("a singular E of index 1: the model of order rank E with the pencil's response") {
  // Before (issue 18): "A(1,1) is NaN", then (issue 17) a refusal. A massless degree of
  // freedom is an algebraic equation whose variable follows the others; eliminated, it moves
  // into D. The reference is C (sE − A)⁻¹ B + D solved on the pencil at each frequency.
  Matrix A(3, 3), B(3, 1);
  A << -1.0, 0.5, 0.3, 0.2, -2.0, 1.0, 0.4, 0.1, -3.0;
  B << 1.0, 0.5, 2.0;
  Matrix massless = Matrix::Identity(3, 3);
  massless(2, 2) = 0.0;
  const SparseStateSpace g = descriptor(massless, A, B);
  const StateSpace d = to_dense(g);
  CHECK(d.states() == 2);
  CHECK(d.state_names == std::vector<std::string>{"xd1", "xd2"});
  CHECK(worst_relative_mismatch(g, d) < 1e-13);
  // The algebraic variable reaches the output: D = −C2 A22⁻¹ B2 = 1·(2/3) with C = [1 1 1].
  CHECK(d.D(0, 0) == doctest::Approx(2.0 / 3.0).epsilon(1e-14));
  // Rank 1 with no zero entry: rows 2 and 3 multiples of row 1.
  Matrix dependent(3, 3);
  dependent << 1.0, 2.0, 3.0, 2.0, 4.0, 6.0, -0.5, -1.0, -1.5;
  const SparseStateSpace h = descriptor(dependent, A, B);
  const StateSpace hd = to_dense(h);
  CHECK(hd.states() == 1);
  CHECK(worst_relative_mismatch(h, hd) < 1e-13);
}

TEST_CASE("a singular E of index above 1, or E = 0, is refused with what was found") {
  // E = [0 1; 0 0], A = I: x2 = 0 is forced by the algebraic equation, and x1 = x2' then
  // holds the derivative of the input: index 2, an improper transfer function.
  Matrix nilpotent = Matrix::Zero(2, 2);
  nilpotent(0, 1) = 1.0;
  const std::string message =
      input_error_of(descriptor(nilpotent, Matrix::Identity(2, 2), Matrix::Ones(2, 1)));
  CHECK(contains(message,
                 "plant: E is singular (numerical rank 1 of 2) and the pencil (A, E) "
                 "has index above 1: the 1 algebraic equations do not determine the 1 "
                 "algebraic variables"));
  CHECK(contains(message, "has numerical rank 0 of 1"));
  CHECK(contains(message, "Export the model in minimal coordinates"));
  CHECK(contains(
      input_error_of(descriptor(Matrix::Zero(2, 2), -Matrix::Identity(2, 2), Matrix::Ones(2, 1))),
      "plant: E is zero: the model has no differential equation"));
}

TEST_CASE("a nonsingular but badly conditioned E is refused with its condition estimate") {
  // cond(E) = 4e9 after row scaling: E^-1 A would carry errors of about 1e-7, more than float's
  // unit roundoff.
  Matrix E(2, 2);
  E << 1.0, 1.0, 1.0, 1.0 + 1e-9;
  const std::string message =
      input_error_of(descriptor(E, -Matrix::Identity(2, 2), Matrix::Ones(2, 1)));
  CHECK(contains(message,
                 "plant: E is too badly conditioned to invert (reciprocal condition "
                 "number "));
  CHECK(contains(message, "after row scaling, limit 5.96e-08"));
  CHECK(contains(message, "work with E^-1 A and E^-1 B"));
}

TEST_CASE("a folder with an index-2 E: every dense command exits 2 naming the folder") {
  test::TempDir dir;
  const auto folder = dir / "plant";
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "A.mtx") << "%%MatrixMarket matrix array real general\n2 2\n1\n0\n0\n1\n";
  std::ofstream(folder / "E.mtx") << "%%MatrixMarket matrix array real general\n2 2\n0\n0\n1\n0\n";
  std::ofstream(folder / "B.mtx") << "%%MatrixMarket matrix array real general\n2 1\n0\n1\n";
  std::ofstream(folder / "C.mtx") << "%%MatrixMarket matrix array real general\n1 2\n1\n0\n";
  std::ofstream(dir / "spec.yaml") << "model: plant\ndiscretize: {sample_time: 1.0e-3, method: "
                                      "zoh}\nemit: {name: M, dir: out}\n";
  const std::string m = "'" + folder.string() + "'", out = "'" + (dir / "out").string() + "'";
  for (const std::string& command :
       std::vector<std::string>{"info " + m, "convert " + m + " -o " + out,
                                "discretize " + m + " --sample-time 1e-3 -o " + out,
                                "hsv --dense " + m, "reduce --dense " + m + " --order 1 -o " + out,
                                "compile '" + (dir / "spec.yaml").string() + "'"}) {
    CAPTURE(command);
    const auto r = test::run_rtmor(command);
    CHECK(r.exit_code == 2);
    CHECK(contains(r.err, folder.string() + ": E is singular (numerical rank 1 of 2) and the "
                                            "pencil (A, E) has index above 1"));
    CHECK_FALSE(contains(r.err, "NaN"));
    CHECK_FALSE(std::filesystem::exists(dir / "out"));
  }
}
