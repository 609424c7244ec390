#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "support/errors.hpp"
#include "verify/csv_signal.hpp"
#include "verify/gaussian_stream.hpp"
#include "verify/test_signals.hpp"

using rtmor::Index;

TEST_CASE("gaussian stream: splitmix64 reproduces the reference sequence for seed 0") {
  // First outputs of Vigna's reference splitmix64.c started from x = 0.
  rtmor::GaussianStream s(0);
  CHECK(s.next_bits() == 0xe220a8397b1dcdafULL);
  CHECK(s.next_bits() == 0x6e789e6aa1b965f4ULL);
  CHECK(s.next_bits() == 0x06c45d188009454fULL);
}

TEST_CASE("gaussian stream: sample mean and variance are those of N(0,1)") {
  rtmor::GaussianStream s(12345);
  const int n = 200000;
  double sum = 0, sum2 = 0, sum4 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = s.next_normal();
    sum += z;
    sum2 += z * z;
    sum4 += z * z * z * z;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // Five standard errors: sd(mean) = 1/√n, sd(var) = √(2/n), sd(4th moment) = √(96/n).
  CHECK(std::abs(mean) < 5.0 / std::sqrt(n));
  CHECK(std::abs(var - 1.0) < 5.0 * std::sqrt(2.0 / n));
  CHECK(std::abs(sum4 / n - 3.0) < 5.0 * std::sqrt(96.0 / n));
}

TEST_CASE("test signals: step, impulse and a constant-frequency chirp have their closed forms") {
  const auto step = rtmor::step_signal(2, 1, 1.0, 0.01);
  CHECK(step.samples() == 101);
  CHECK(step.values.col(1).minCoeff() == 1.0);
  CHECK(step.values.col(0).cwiseAbs().maxCoeff() == 0.0);

  const auto impulse = rtmor::impulse_signal(1, 0, 1.0, 0.01);
  CHECK(impulse.values.sum() * impulse.dt == doctest::Approx(1.0).epsilon(1e-15));

  const auto sine = rtmor::chirp_signal(1, 0, 1.0, 1e-3, 5.0, 5.0);
  for (Index k = 0; k < sine.samples(); k += 37)
    CHECK(sine.values(k, 0) ==
          doctest::Approx(std::sin(2 * std::numbers::pi * 5.0 * 1e-3 * static_cast<double>(k)))
              .epsilon(1e-12));
}

TEST_CASE("test signals: the sweep's instantaneous frequency goes from f0 to f1") {
  // Count zero crossings in a short window at each end: a sine of frequency f crosses 2f
  // times per second.
  const double dt = 1e-5, T = 2.0;
  const auto chirp = rtmor::chirp_signal(1, 0, T, dt, 10.0, 1000.0);
  const auto crossings = [&](Index first, Index count) {
    int c = 0;
    for (Index k = first; k + 1 < first + count; ++k)
      c += (chirp.values(k, 0) < 0) != (chirp.values(k + 1, 0) < 0);
    return c;
  };
  const Index window = static_cast<Index>(0.02 / dt);  // 20 ms
  // Frequency at t ≈ 10 ms is 10·100^{0.005} ≈ 10.2 Hz: 0 or 1 crossings in 20 ms.
  CHECK(crossings(0, window) <= 1);
  // Around T - 10 ms it is 1000·100^{-0.005} ≈ 977 Hz: about 39 crossings in 20 ms.
  const int end_crossings = crossings(chirp.samples() - window, window);
  CHECK(end_crossings >= 37);
  CHECK(end_crossings <= 41);
}

TEST_CASE("test signals: noise is reproducible, unit RMS and band-limited") {
  const double dt = 1e-3, f1 = 50.0;
  const auto a = rtmor::noise_signal(1, 0, 2.0, dt, f1, 7);
  const auto b = rtmor::noise_signal(1, 0, 2.0, dt, f1, 7);
  const auto c = rtmor::noise_signal(1, 0, 2.0, dt, f1, 8);
  CHECK((a.values - b.values).cwiseAbs().maxCoeff() == 0.0);
  CHECK((a.values - c.values).cwiseAbs().maxCoeff() > 0.1);
  const Index n = a.samples();
  CHECK(std::sqrt(a.values.squaredNorm() / static_cast<double>(n)) ==
        doctest::Approx(1.0).epsilon(1e-12));
  // Energy above 2·f1 by a direct DFT. For a 2nd-order Butterworth on white noise the expected
  // fraction is ∫_2^10 df/(1+f^4) / ∫_0^10 df/(1+f^4) ≈ 3.7% (Nyquist = 10 f1); 10% allows for
  // the randomness of a 2001-sample record.
  double total = 0, high = 0;
  for (Index j = 0; j <= n / 2; ++j) {
    std::complex<double> X = 0;
    for (Index k = 0; k < n; ++k)
      X += a.values(k, 0) * std::polar(1.0, -2 * std::numbers::pi * static_cast<double>(j * k) /
                                                static_cast<double>(n));
    const double f = static_cast<double>(j) / (static_cast<double>(n) * dt);
    total += std::norm(X);
    if (f > 2 * f1)
      high += std::norm(X);
  }
  CHECK(high / total < 0.10);
  CHECK(high / total > 0.005);  // filtered, not removed: a 2nd-order roll-off leaks
}

TEST_CASE("csv signal: columns are matched to the model inputs by name") {
  const std::string text = "# rig log\r\ntime, b ,a\r\n0,1,10\r\n0.5,2,20\r\n\r\n1.0,3,30\r\n";
  const auto s = rtmor::parse_csv_signal(text, "log.csv", {"a", "b"});
  CHECK(s.dt == 0.5);
  CHECK(s.hold == rtmor::Hold::kFirstOrder);
  REQUIRE(s.samples() == 3);
  CHECK(s.values(2, 0) == 30.0);
  CHECK(s.values(2, 1) == 3.0);
}

namespace {
rtmor::SourceLocation csv_error_at(const std::string& text) {
  try {
    rtmor::parse_csv_signal(text, "log.csv", {"force"});
  } catch (const rtmor::InputError& e) {
    return e.where();
  }
  return {};
}
}  // namespace

TEST_CASE("csv signal: a bad row fails with its line number and column") {
  auto where = csv_error_at("time,force\n0,1\n0.1,2\n0.2,x3\n");
  CHECK(where.file == "log.csv");
  CHECK(where.line == 4);
  CHECK(where.column == 5);
  where = csv_error_at("time,force\n0,1\n0.1,2,7\n");  // one field too many
  CHECK(where.line == 3);
  CHECK(where.column == 7);
  where = csv_error_at("time,force\n0,1\n0.1,2\n0.25,3\n");  // not uniform
  CHECK(where.line == 4);
  CHECK(where.column == 1);
  where = csv_error_at("time,torque\n0,1\n");  // unknown input
  CHECK(where.line == 1);
  CHECK(where.column == 6);
}
