#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <numbers>

#include "verify/error_measures.hpp"
#include "verify/metric.hpp"
#include "verify/metric_report.hpp"

using rtmor::Vector;
using cvec = Eigen::VectorXcd;

TEST_CASE("time errors: max, RMS and peak-relative values of a hand-computed case") {
  Vector full(4), other(4);
  full << 0, 1, 2, -4;
  other << 0, 1.1, 2, -4.2;
  const auto e = rtmor::time_errors(full, other, 0.0);
  CHECK(e.max_abs == doctest::Approx(0.2));
  CHECK(e.rms == doctest::Approx(std::sqrt((0.01 + 0.04) / 4)));
  CHECK(e.peak == 4.0);
  CHECK(e.peak_relative == doctest::Approx(0.05));
  CHECK(e.rms_relative == doctest::Approx(std::sqrt(0.0125) / 4));
  // An unexcited channel: the floor replaces the zero peak.
  const auto z = rtmor::time_errors(Vector::Zero(4), Vector::Constant(4, 1e-18), 1e-9);
  CHECK(z.peak_relative == doctest::Approx(1e-9));
}

TEST_CASE("frequency errors: a gain change and a pure delay of a first-order lag") {
  const int n = 50;
  cvec g(n), scaled(n), delayed(n);
  const double tau = 1e-3;
  double worst_phase = 0;
  for (int i = 0; i < n; ++i) {
    const double w = std::pow(10.0, -1.0 + 4.0 * i / (n - 1));  // 0.1 .. 1000 rad/s
    g(i) = 1.0 / std::complex<double>(1.0, w);
    scaled(i) = 1.01 * g(i);
    delayed(i) = g(i) * std::polar(1.0, -w * tau);
    worst_phase = std::max(worst_phase, w * tau * 180 / std::numbers::pi);
  }
  const auto a = rtmor::frequency_errors(g, scaled);
  CHECK(a.magnitude_relative == doctest::Approx(0.01).epsilon(1e-9));
  CHECK(a.phase_deg < 1e-12);
  const auto b = rtmor::frequency_errors(g, delayed);
  CHECK(b.magnitude_relative < 1e-14);
  // |g(1000)| ≈ 1e-3 = floor·max|g|: the last point is still counted for the phase.
  CHECK(b.phase_deg == doctest::Approx(worst_phase).epsilon(1e-9));
}

TEST_CASE("frequency errors: below the magnitude floor the error is relative to the floor") {
  cvec g(2), other(2);
  g << 1.0, 1e-6;
  other << 1.0, 2e-6;
  const auto e = rtmor::frequency_errors(g, other);
  CHECK(e.magnitude_relative == doctest::Approx(1e-6 / rtmor::kMagnitudeFloor));
}

TEST_CASE("tolerances: a limit applies to every metric of its name, NaN never passes") {
  std::vector<rtmor::Metric> metrics = {
      {"y1", "step(u)", "time_peak_relative", "reduced", 0.5e-2, {}, true, ""},
      {"y2", "step(u)", "time_peak_relative", "reduced", 2e-2, {}, true, ""},
      {"y1/u", "band", "magnitude_relative", "reduced", NAN, {}, true, ""},
      {"all", "band", "hinf_relative", "reduced", 1e-3, {}, true, ""},
  };
  rtmor::apply_tolerances(metrics, {{"time_peak_relative", 1e-2}, {"magnitude_relative", 1.0}});
  CHECK(metrics[0].pass);
  CHECK_FALSE(metrics[1].pass);
  CHECK_FALSE(metrics[2].pass);
  CHECK(metrics[3].pass);
  CHECK_FALSE(metrics[3].limit.has_value());
  CHECK_FALSE(rtmor::all_pass(metrics));

  const std::string table = rtmor::format_metric_table(metrics);
  CHECK(table.find("compare: FAIL (2 of 3 limits exceeded: time_peak_relative, "
                   "magnitude_relative)") != std::string::npos);

  const auto doc = nlohmann::json::parse(rtmor::metrics_to_json(metrics));
  CHECK(doc["pass"] == false);
  REQUIRE(doc["metrics"].size() == 4);
  CHECK(doc["metrics"][1]["channel"] == "y2");
  CHECK(doc["metrics"][1]["limit"] == 1e-2);
  CHECK(doc["metrics"][1]["pass"] == false);
  CHECK(doc["metrics"][2]["value"].is_null());
  CHECK(doc["metrics"][3]["limit"].is_null());
}
