#include <doctest/doctest.h>

#include <algorithm>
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
  CHECK(e.worst == 3);  // |−4.2 − (−4)| = 0.2 is the largest difference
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
  CHECK(b.phase_worst == n - 1);  // the delay's phase grows with ω
}

TEST_CASE("frequency errors: the worst magnitude and phase are located at their grid points") {
  cvec g = cvec::Constant(5, 1.0), other = cvec::Constant(5, 1.0);
  other(1) = 1.2;                   // magnitude 20 % off at point 1
  other(3) = std::polar(1.0, 0.1);  // phase 0.1 rad off at point 3
  const auto e = rtmor::frequency_errors(g, other);
  CHECK(e.magnitude_worst == 1);
  CHECK(e.phase_worst == 3);
  CHECK(e.magnitude_relative == doctest::Approx(0.2));
  CHECK(e.phase_deg == doctest::Approx(0.1 * 180 / std::numbers::pi));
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

TEST_CASE("metric table: the worst point in each row and the JSON, and the summary's rows") {
  std::vector<rtmor::Metric> metrics = {
      {"y1", "step(u)", "time_peak_relative", "discrete", 0.5e-2, {}, true, ""},
      {"y2", "step(u)", "time_peak_relative", "discrete", 2e-2, {}, true, ""},
      {"y3", "step(u)", "time_peak_relative", "discrete", 3e-2, {}, true, ""},
      {"y1", "step(u)", "time_rms", "discrete", 1e-4, {}, true, ""},
      {"y2", "step(u)", "time_rms", "discrete", 2e-4, {}, true, ""},
      {"y1/u", "band", "magnitude_relative", "reduced", 1e-3, {}, true, ""},
  };
  metrics[0].worst_s = 0.25;
  metrics[1].worst_s = 1.5;
  metrics[2].worst_s = 0.75;
  metrics[5].worst_hz = 12.5;
  rtmor::apply_tolerances(metrics, {{"time_peak_relative", 1e-2}});
  const std::string full = rtmor::format_metric_table(metrics);
  CHECK(full.find("worst at") != std::string::npos);
  CHECK(full.find("FAIL    1.5 s") != std::string::npos);
  CHECK(full.find("info    12.5 Hz") != std::string::npos);
  CHECK(full.find("info    -") != std::string::npos);  // an RMS has no worst point

  // Summary: the two failing rows (y2, y3), the worst time_rms (y2) and the only
  // magnitude_relative; not y1's passing peak nor y1's smaller RMS.
  const std::string summary = rtmor::format_metric_table(metrics, rtmor::MetricRows::kSummary);
  CHECK(std::count(summary.begin(), summary.end(), '\n') == 1 + 4 + 2);
  CHECK(summary.find("y1       step(u)  discrete  time_peak_relative") == std::string::npos);
  CHECK(summary.find("y1       step(u)  discrete  time_rms ") == std::string::npos);
  CHECK(summary.find("y2       step(u)  discrete  time_rms ") != std::string::npos);
  CHECK(summary.find("(4 of 6 rows: the failing ones and the worst of each metric") !=
        std::string::npos);
  // The verdict counts every row, shown or not.
  CHECK(summary.find("compare: FAIL (2 of 3 limits exceeded: time_peak_relative)") !=
        std::string::npos);

  const auto doc = nlohmann::json::parse(rtmor::metrics_to_json(metrics));
  CHECK(doc["metrics"][1]["worst_at_s"] == 1.5);
  CHECK(doc["metrics"][5]["worst_at_hz"] == 12.5);
  CHECK_FALSE(doc["metrics"][3].contains("worst_at_s"));
  CHECK_FALSE(doc["metrics"][3].contains("worst_at_hz"));
}
