// The hand-derived closed-form zoh of the 1-DOF washer against a second algorithm: the
// matrix exponential (Eigen's scaling and squaring Pade, unsupported/MatrixFunctions) of the
// augmented matrix [[A, B], [0, 0]] T, whose top blocks are Ad and Bd (Van Loan, 1978); then
// the headers `rtmor compile` generated at build time for the demo (modal realization, from
// the Adams export in models/washer_1dof/) against that closed form, output for output.
#include <doctest/doctest.h>

#include <cmath>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include "rig_demo/demo_washer_model.hpp"
#include "rtmor/rt/model_contract.hpp"
#include "washer_1dof_closed_form.hpp"

namespace {

template <int Rate>
void check_against_expm() {
  using Model = rtmor::test::Washer1DofClosedForm<Rate>;
  static_assert(rtmor::rt::check_model_contract<Model>());
  const double m = 22.0, k = 6000.0, T = Model::kSamplePeriod;
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  M(0, 1) = 1.0;
  M(1, 0) = -k / m;
  M(1, 2) = 1.0 / m;
  const Eigen::Matrix3d E = (M * T).exp();
  // Read Ad column by column (unit initial states, zero input) and Bd (zero state, unit
  // input) through the class's own update.
  for (int column = 0; column < 2; ++column) {
    Model model;
    model.set_state(column == 0 ? 1.0 : 0.0, column == 1 ? 1.0 : 0.0);
    const double u = 0.0;
    model.update(&u);
    CHECK(model.state()[0] == doctest::Approx(E(0, column)).epsilon(1e-12));
    CHECK(model.state()[1] == doctest::Approx(E(1, column)).epsilon(1e-12));
  }
  Model model;
  model.reset();
  const double u = 1.0;
  double y = -1.0;
  model.step(&u, &y);
  CHECK(y == 0.0);  // D = 0 and x0 = 0
  CHECK(model.state()[0] == doctest::Approx(E(0, 2)).epsilon(1e-10));
  CHECK(model.state()[1] == doctest::Approx(E(1, 2)).epsilon(1e-10));
}

}  // namespace

TEST_CASE("closed-form washer zoh equals the augmented matrix exponential at every demo rate") {
  check_against_expm<1000>();
  check_against_expm<2000>();
  check_against_expm<5000>();
  check_against_expm<10000>();
}

TEST_CASE(
    "closed-form washer: the discrete static gain is 1/K_eq and the poles lie on the unit circle") {
  rtmor::test::Washer1DofClosedForm<5000> model;
  model.reset();
  // The undamped washer under a constant force oscillates about F/K_eq: the mean of x2 over
  // whole periods is F/K_eq (the DC gain 1/K_eq = 1.667e-4 m/N of models/washer_1dof).
  const double F = 60.0;
  const double period_cycles = 5000.0 * 2 * M_PI / std::sqrt(6000.0 / 22.0);
  const int n = static_cast<int>(std::round(period_cycles * 20));
  double sum = 0, y = 0;
  for (int i = 0; i < n; ++i) {
    model.step(&F, &y);
    sum += y;
  }
  CHECK(sum / n == doctest::Approx(F / 6000.0).epsilon(2e-3));
  // Energy is conserved (|z| = 1): the amplitude after 20 periods is still F/K_eq.
  double peak = 0;
  for (int i = 0; i < static_cast<int>(period_cycles) + 1; ++i) {
    model.step(&F, &y);
    peak = std::fmax(peak, y);
  }
  CHECK(peak == doctest::Approx(2 * F / 6000.0).epsilon(1e-4));
}

namespace {

// The largest |y_generated - y_closed_form| over `steps` steps of the force history u(k),
// relative to the closed form's peak |y|; both start from x = 0.
template <int Rate, class Force>
double generated_vs_closed_form(int steps, Force force) {
  using Generated = rtmor::examples::WasherModel<Rate>;
  using Closed = rtmor::test::Washer1DofClosedForm<Rate>;
  static_assert(rtmor::rt::check_model_contract<Generated>());
  static_assert(Generated::kStates == 2 && Generated::kInputs == 1 && Generated::kOutputs == 1);
  static_assert(Generated::kSamplePeriod == Closed::kSamplePeriod);
  Generated generated;
  Closed closed;
  generated.reset();
  closed.reset();
  double worst = 0.0, peak = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double u = force(k * Closed::kSamplePeriod);
    double yg = 0.0, yc = 0.0;
    generated.step(&u, &yg);
    closed.step(&u, &yc);
    worst = std::fmax(worst, std::fabs(yg - yc));
    peak = std::fmax(peak, std::fabs(yc));
  }
  return worst / peak;
}

template <int Rate>
void check_generated_against_closed_form() {
  CAPTURE(Rate);
  // 10 s: 26 periods of the 2.63 Hz mode, so a frequency or gain error of the generated
  // coefficients accumulates into a visible phase drift. Both are exact zoh of the same
  // model; what differs is the arithmetic (modal coordinates, rounding), hence 1e-9.
  const int steps = 10 * Rate;
  CHECK(generated_vs_closed_form<Rate>(steps, [](double) { return 60.0; }) < 1e-9);
  CHECK(generated_vs_closed_form<Rate>(
            steps, [](double t) { return 40.0 * std::sin(2 * M_PI * 1.5 * t); }) < 1e-9);
}

}  // namespace

TEST_CASE("generated washer headers: step and sine responses equal the closed form at every rate") {
  check_generated_against_closed_form<1000>();
  check_generated_against_closed_form<2000>();
  check_generated_against_closed_form<5000>();
  check_generated_against_closed_form<10000>();
}
