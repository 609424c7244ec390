// Discretizations that would be wrong are refused, not written (issue 17, item 9):
//   - a matrix exponential beyond the accuracy limit of discretize/matrix_exponential.hpp
//     (|M|_1 > 2^29 after balancing) is a NumericalError before anything is computed; below it
//     the error is within the documented estimate |M|_1 * u, checked against the closed form of
//     a rotation;
//   - an exponential that overflows (an unstable model at a large step) names the growth per
//     step, e^(Re(p) T), not the output folder;
//   - any other non-finite entry of the result (huge gains, tustin) names the method, the
//     matrix and the entry.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <tuple>

#include "discretize/discretize.hpp"
#include "discretize/matrix_exponential.hpp"
#include "io/model_folder.hpp"
#include "support/error_message.hpp"
#include "support/errors.hpp"
#include "support/run_command.hpp"

using namespace rtmor;
using rtmor::test::contains;

namespace {

StateSpace model_of(Matrix A, Matrix B, Matrix C) {
  StateSpace s;
  s.A = std::move(A);
  s.B = std::move(B);
  s.C = std::move(C);
  s.D = Matrix::Zero(s.C.rows(), s.B.cols());
  fill_default_names(s);
  return s;
}

// x'' = -w^2 x as a rotation: A = [[0, w], [-w, 0]], force on the second state.
StateSpace rotation(double w) {
  Matrix A(2, 2), B(2, 1), C(1, 2);
  A << 0.0, w, -w, 0.0;
  B << 0.0, 1.0;
  C << 1.0, 0.0;
  return model_of(A, B, C);
}

std::string numerical_error_of(const StateSpace& model, DiscretizationMethod method, double T) {
  DiscretizationOptions options;
  options.method = method;
  options.sample_time = T;
  return test::error_message<NumericalError>([&] { discretize(model, options, "m"); });
}

}  // namespace

TEST_CASE("zoh below the exponential's accuracy limit is within the estimate |M|_1 * u") {
  // e^{A T} of the rotation is [[cos θ, sin θ], [-sin θ, cos θ]], θ = wT, and Bd = [(1 - cos θ)/w,
  // sin θ / w]. With θ = 1e8 (|M|_1 = θ, 25 squarings) the entries are exact to about θ·u =
  // 1.1e-8: that is the estimate the limit is built on, and it must hold here. (Measured with
  // Eigen 3.4: error / estimate between 0.2 and 0.96 for θ from 1e2 to 5e8, the last just
  // below the limit 2^29, where the error 5.3e-8 reaches float's unit roundoff 6e-8.) The
  // entries of Bd, sums of two such entries over θ, get twice the estimate.
  const double u = std::numeric_limits<double>::epsilon() / 2.0;
  for (const double theta : {1e2, 1e5, 1e8}) {
    CAPTURE(theta);
    const StateSpace d = discretize_zoh(rotation(theta), 1.0);
    const double c = std::cos(theta), s = std::sin(theta);
    Matrix expected(2, 2);
    expected << c, s, -s, c;
    const double estimate = theta * u;
    CHECK((d.A - expected).cwiseAbs().maxCoeff() <= estimate);
    CHECK(std::abs(d.B(0, 0) - (1.0 - c) / theta) <= 2.0 * estimate / theta);
    CHECK(std::abs(d.B(1, 0) - s / theta) <= 2.0 * estimate / theta);
  }
}

TEST_CASE("zoh and foh refuse an exponential beyond the accuracy limit, before computing it") {
  // θ = 1e9 > 2^29: the estimate 1.1e-7 exceeds float's unit roundoff.
  const std::string rotation_error =
      numerical_error_of(rotation(1e9), DiscretizationMethod::kZoh, 1.0);
  CHECK(contains(rotation_error,
                 "zoh at T = 1 s: the matrix exponential of M = [A B; 0 0]*T "
                 "cannot be computed accurately: |M|_1 = 1e+09 after balancing"));
  CHECK(contains(rotation_error, "Try a sample time below 0.537 s"));

  // The probe's reproduction: A = [0 1e300; -1e300 -2] at 1 ms gave all-zero A_d and B_d, exit 0.
  Matrix A(2, 2), B(2, 1), C(1, 2);
  A << 0.0, 1e300, -1e300, -2.0;
  B << 0.0, 1.0;
  C << 1.0, 0.0;
  const StateSpace huge = model_of(A, B, C);
  for (const auto method : {DiscretizationMethod::kZoh, DiscretizationMethod::kFoh}) {
    const std::string message = numerical_error_of(huge, method, 1e-3);
    CAPTURE(message);
    CHECK(contains(message, to_string(method) + " at T = 0.001 s: the matrix exponential"));
    CHECK(contains(message, "|M|_1 = 1e+297 after balancing (|A T|_1 = 1e+297"));
    CHECK(contains(message, "its relative error could reach"));
    CHECK(contains(message, "Try a sample time below 5.37e-292 s, or check the model's units"));
  }
}

TEST_CASE("an unstable model at a large step is refused for its growth per step") {
  // x' = 1000 x at T = 1 s: e^1000 overflows; the message used to be "OUT: A(1,1) is Inf", about
  // the output folder.
  const StateSpace unstable =
      model_of(Matrix::Constant(1, 1, 1000.0), Matrix::Ones(1, 1), Matrix::Ones(1, 1));
  for (const auto method : {DiscretizationMethod::kZoh, DiscretizationMethod::kFoh}) {
    const std::string message = numerical_error_of(unstable, method, 1.0);
    CAPTURE(message);
    CHECK(contains(message, to_string(method) +
                                " at T = 1 s: the discrete model is not finite (A_d(1,1) is Inf)"));
    CHECK(
        contains(message, "the model is unstable, its fastest-growing pole has Re(p) = 1000 1/s"));
    CHECK(contains(message, "e^(Re(p)*T) = e^1000, is beyond the double range (e^709.78)"));
    CHECK(contains(message, "Try a sample time below 0.355 s"));
  }
  // The suggested step works: e^(1000 * 0.35) = e^350 is finite.
  const StateSpace d = discretize_zoh(unstable, 0.35);
  CHECK(d.A(0, 0) == doctest::Approx(std::exp(350.0)).epsilon(1e-12));
}

TEST_CASE("a result beyond the double range from huge gains names the method and the entry") {
  // foh: D_d = D + C Γ₂ with Γ₂ = b (e^{aT} - 1 - aT)/(a² T) = 10 e^-1 and C = 1e308.
  const StateSpace gains = model_of(Matrix::Constant(1, 1, -1.0), Matrix::Constant(1, 1, 10.0),
                                    Matrix::Constant(1, 1, 1e308));
  CHECK(contains(numerical_error_of(gains, DiscretizationMethod::kFoh, 1.0),
                 "foh at T = 1 s: the discrete model is not finite (D_d(1,1) is Inf)"));
  // tustin: D_d = D + C M B / α with M = (1 - a/α)⁻¹ ≈ α for α = 2/T = 2e-10: C B = 1e600.
  const StateSpace both = model_of(Matrix::Constant(1, 1, -1.0), Matrix::Constant(1, 1, 1e300),
                                   Matrix::Constant(1, 1, 1e300));
  CHECK(contains(numerical_error_of(both, DiscretizationMethod::kTustin, 1e10),
                 "tustin at T = 1e+10 s: the discrete model is not finite (D_d(1,1) is Inf)"));
}

TEST_CASE("tustin with a pole exactly at alpha = 2/T is refused as singular") {
  // I - A/alpha = diag(0, 1.0005) has an exact zero pivot, for which Eigen's rcond() estimate
  // is 1, not 0 (analysis/reciprocal_condition.hpp).
  Matrix A = Matrix::Zero(2, 2);
  A(0, 0) = 2000.0;
  A(1, 1) = -1.0;
  const StateSpace pole_at_alpha = model_of(A, Matrix::Ones(2, 1), Matrix::Ones(1, 2));
  CHECK(contains(numerical_error_of(pole_at_alpha, DiscretizationMethod::kTustin, 1e-3),
                 "tustin: I - A/alpha is singular"));
}

TEST_CASE("rtmor discretize exits 3 with the reason and writes nothing for a wrong result") {
  test::TempDir dir;
  const auto write = [&](const std::string& folder, const std::string& a) {
    std::filesystem::create_directories(dir / folder);
    std::ofstream(dir / folder / "A.mtx") << "%%MatrixMarket matrix array real general\n" << a;
    std::ofstream(dir / folder / "B.mtx")
        << "%%MatrixMarket matrix array real general\n2 1\n0\n1\n";
    std::ofstream(dir / folder / "C.mtx")
        << "%%MatrixMarket matrix array real general\n1 2\n1\n0\n";
  };
  write("huge", "2 2\n0\n-1e300\n1e300\n-2\n");
  write("unstable", "2 2\n1000\n0\n0\n-1\n");
  for (const auto& [model, step, expected] : {std::tuple<std::string, std::string, std::string>{
                                                  "huge", "1e-3", "cannot be computed accurately"},
                                              {"unstable", "1", "the model is unstable"}}) {
    CAPTURE(model);
    const auto out = dir / (model + "_d");
    const auto result = test::run_rtmor("discretize '" + (dir / model).string() +
                                        "' --sample-time " + step + " -o '" + out.string() + "'");
    CHECK(result.exit_code == 3);
    CHECK(contains(result.err, "rtmor: numerical failure: zoh at T = "));
    CHECK(contains(result.err, expected));
    CHECK_FALSE(contains(result.err, out.string()));
    CHECK_FALSE(std::filesystem::exists(out));
  }
}
