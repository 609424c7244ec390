// `rtmor compile` with a reduce section at the edge of the order (issue 17, item 5): a reduction
// that keeps no state is exit 2 at the spec's reduce line, with the reason, and nothing is
// written (before: SIGSEGV in realize); one that keeps only the rigid-body states emits a header
// that builds and steps like the rigid-body part of the model.
#include <doctest/doctest.h>

#include <Eigen/SVD>
#include <Eigen/SparseLU>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>

#include "emit/generated_code.hpp"
#include "io/model_folder.hpp"
#include "model/lattice_model.hpp"
#include "pipeline/compile.hpp"
#include "pipeline/spec.hpp"
#include "reduce/reduction_fixtures.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using namespace rtmor;
using rtmor::test::run_rtmor;

namespace {

const std::string kShippedModel = std::string(RTMOR_SOURCE_DIR) + "/models/two_mass_chain";

void write_spec(const std::filesystem::path& spec, const std::string& model,
                const std::string& reduce, const std::string& emit) {
  std::ofstream(spec) << "model: '" << model << "'\n"
                      << "discretize: {sample_time: 1.0e-3, method: zoh}\n"
                      << "reduce: " << reduce << "\n"
                      << "emit: " << emit << "\n";
}

}  // namespace

TEST_CASE("compile refuses a reduction that keeps no state at the reduce line, writing nothing") {
  test::TempDir dir;
  for (const auto& [reduce, expected] :
       {std::pair<std::string, std::string>{"{hsv_tol: 2}", "HSV tolerance 2 keeps no state"},
        {"{error_budget: 1}", "error budget 1 keeps no state"}}) {
    CAPTURE(reduce);
    write_spec(dir / "spec.yaml", kShippedModel, reduce, "{name: M, dir: out}");
    const auto result = run_rtmor("compile '" + (dir / "spec.yaml").string() + "'");
    CHECK(result.exit_code == 2);
    CHECK(result.err.find((dir / "spec.yaml").string() + ":3:") != std::string::npos);
    CHECK(result.err.find(expected) != std::string::npos);
    CHECK(result.err.find("the reduced model would be the feedthrough D alone") !=
          std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir / "out"));
  }
}

TEST_CASE("compile keeps the rigid-body states alone: the header steps as 1/(4 s^2)") {
  // Free-free chain of 4 unit masses, force on the first, position of the last: G(s) = 1/(4 s^2)
  // plus the flexible modes. hsv_tol 2 keeps no stable state, so Gr = 1/(4 s^2), whose exact
  // response to a unit step is y(t) = t^2 / 8; zoh is exact for a step, so y[k] = (kT)^2 / 8.
  test::TempDir dir;
  write_model_folder(test::free_chain(4, 0.05), dir / "chain");
  write_spec(dir / "spec.yaml", (dir / "chain").string(), "{hsv_tol: 2}",
             "{name: Rigid, scalar: double, realization: dense, dir: out}");
  const auto result = run_rtmor("compile '" + (dir / "spec.yaml").string() + "'");
  REQUIRE_MESSAGE(result.exit_code == 0, result.err);
  CHECK(result.out.find("reduced      8 -> 2 states (2 marginal/unstable kept)") !=
        std::string::npos);
  const std::string header = test::slurp(dir / "out" / "Rigid.hpp");
  CHECK(header.find("static constexpr int kStates = 2;") != std::string::npos);

  const Index steps = 200;
  const test::GeneratedRun run =
      test::build_and_run(dir / "out", "Rigid.hpp", "Rigid", Matrix::Ones(1, steps));
  REQUIRE_MESSAGE(run.built, run.build_log);
  REQUIRE(run.outputs.cols() == steps);
  const double T = 1e-3, last = std::pow((steps - 1) * T, 2) / 8.0;
  for (Index k = 0; k < steps; ++k) {
    CAPTURE(k);
    const double t = static_cast<double>(k) * T;
    // Round-off of the Sylvester split and the exponential, relative to the largest output.
    CHECK(std::abs(run.outputs(0, k) - t * t / 8.0) <= 1e-9 * last);
  }
}

TEST_CASE("compile with reduce.path: sparse reduces a lattice by low-rank ADI and emits a header") {
  // Issue 18: the compile stage used to take the dense path only. A damped 2-D lattice of 600
  // states (E = diag(I, M)) through the sparse path: the summary names it, the header holds the
  // order asked for, and the reduced model (never densified from the full one) matches the full
  // model's response within the a-priori bound at sampled frequencies, the full response solved
  // on the sparse pencil itself.
  test::TempDir dir;
  LatticeParameters p;
  p.nx = 20;
  p.ny = 15;
  const SparseStateSpace full = lattice_model(p);
  write_model_folder(full, dir / "lattice");
  write_spec(dir / "spec.yaml", (dir / "lattice").string(), "{path: sparse, order: 12}",
             "{name: Lattice, dir: out}");
  const CompileOutput out = compile_model(load_compile_spec(dir / "spec.yaml"));
  CHECK(out.summary.find("path sparse low-rank (requested)") != std::string::npos);
  REQUIRE(out.reduction.has_value());
  CHECK(out.reduction->path.sparse());
  CHECK(out.reduced.states() == 12);
  CHECK(out.files.at("Lattice.hpp").find("static constexpr int kStates = 12;") !=
        std::string::npos);
  const double bound = out.reduction->error_bound;
  CHECK(bound > 0.0);
  for (const double w : {0.0, 0.5, 2.0, 10.0, 50.0}) {
    CAPTURE(w);
    const std::complex<double> s(0.0, w);
    const Eigen::SparseMatrix<std::complex<double>> pencil =
        (s * full.E.cast<std::complex<double>>() - full.A.cast<std::complex<double>>());
    Eigen::SparseLU<Eigen::SparseMatrix<std::complex<double>>> lu(pencil);
    const Eigen::MatrixXcd reference =
        full.C.cast<std::complex<double>>() * lu.solve(full.B.cast<std::complex<double>>().eval()) +
        full.D.cast<std::complex<double>>();
    const Eigen::MatrixXcd error = reference - test::dense_response(out.reduced, s);
    // The ADI residual (1e-10 relative) adds to the bound; 1e-6 of it is far above that.
    CHECK(Eigen::JacobiSVD<Eigen::MatrixXcd>(error).singularValues()(0) <= bound * (1.0 + 1e-6));
  }
}
