// to_dense of a descriptor model E x' = A x + B u (issue 17, item 9): E^-1 A and E^-1 B when E
// is safely invertible, an InputError naming the model otherwise. Before, a singular E gave
// "A(1,1) is NaN" about the output folder (or none at all for info).
//
// Independent checks: a diagonal E gives the exact row divisions, a full E the residual
// E (E^-1 A) - A at round-off; a singular E has a known rank.
#include <doctest/doctest.h>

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

TEST_CASE("a singular E is an InputError naming the model and its numerical rank") {
  Matrix A = Matrix::Identity(3, 3) * -1.0, B = Matrix::Ones(3, 1);
  Matrix massless = Matrix::Identity(3, 3);
  massless(2, 2) = 0.0;  // a massless degree of freedom: an algebraic equation
  CHECK(contains(input_error_of(descriptor(massless, A, B)),
                 "plant: E is singular (numerical rank 2 of 3): the dense commands (info, "
                 "convert, discretize, compile, compare; hsv and reduce on the dense path) work "
                 "with E^-1 A and E^-1 B and need a nonsingular E; descriptor models with a "
                 "singular E are not supported yet"));
  // Rank 1 with no zero entry: rows 2 and 3 are multiples of row 1, at other scales.
  Matrix dependent(3, 3);
  dependent << 1.0, 2.0, 3.0, 2e6, 4e6, 6e6, -3e-4, -6e-4, -9e-4;
  CHECK(contains(input_error_of(descriptor(dependent, A, B)),
                 "E is singular (numerical rank 1 of 3)"));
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
  CHECK(contains(message, "need a nonsingular E"));
}

TEST_CASE("a folder with a singular E: every dense command exits 2 naming the folder") {
  test::TempDir dir;
  const auto folder = dir / "plant";
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "A.mtx")
      << "%%MatrixMarket matrix array real general\n2 2\n0\n-1\n1\n-2\n";
  std::ofstream(folder / "E.mtx") << "%%MatrixMarket matrix array real general\n2 2\n1\n0\n0\n0\n";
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
    CHECK(contains(r.err, folder.string() + ": E is singular (numerical rank 1 of 2)"));
    CHECK_FALSE(contains(r.err, "NaN"));
    CHECK_FALSE(std::filesystem::exists(dir / "out"));
  }
}
