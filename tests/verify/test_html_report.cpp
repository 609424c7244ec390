#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <fstream>
#include <numbers>

#include "headless_chromium.hpp"
#include "support/file_io.hpp"
#include "verify/html_report.hpp"
#include "verify/metric_report.hpp"
#include "verify/plot_library.hpp"
#include "verify/time_response.hpp"

using rtmor::Index;
using rtmor::Matrix;

namespace {

// A comparison of the lag 1/(1+s) with the slightly wrong 1.01/(1+1.02 s), assembled from
// closed forms so that the report can be checked without the rest of the pipeline.
rtmor::ComparisonResult lag_comparison() {
  rtmor::ComparisonResult r;
  r.input_names = {"force"};
  r.output_names = {"disp"};
  r.full_order = 1;
  r.reduced_order = 1;
  r.nyquist_hz = 50.0;
  const Index n = 200;
  r.frequency_hz.resize(n);
  for (Index k = 0; k < n; ++k) {
    const double f = std::pow(10.0, -2.0 + 4.0 * static_cast<double>(k) / (n - 1));
    r.frequency_hz(k) = f;
    const std::complex<double> s(0, 2 * std::numbers::pi * f);
    r.full_response.push_back(Eigen::MatrixXcd::Constant(1, 1, 1.0 / (1.0 + s)));
    r.reduced_response.push_back(Eigen::MatrixXcd::Constant(1, 1, 1.01 / (1.0 + 1.02 * s)));
    if (f < r.nyquist_hz)
      r.discrete_response.push_back(
          Eigen::MatrixXcd::Constant(1, 1, 1.01 / (1.0 + 1.02 * s) * std::exp(-s * 0.005)));
  }
  r.reduction.hsv = rtmor::Vector{{0.5, 0.1, 1e-3, 1e-5}};
  r.reduction.stable_order = 2;
  r.reduction.error_bound = 2 * (1e-3 + 1e-5);
  rtmor::StateSpace g, gr;
  g.A = Matrix::Constant(1, 1, -1.0);
  g.B = g.C = Matrix::Constant(1, 1, 1.0);
  g.D = Matrix::Zero(1, 1);
  gr = g;
  gr.A(0, 0) = -1.0 / 1.02;
  gr.B(0, 0) = 1.01 / 1.02;
  rtmor::TimeRun run;
  run.input = rtmor::step_signal(1, 0, 5.0, 0.01);
  run.input.name = "step(force)";
  run.full = rtmor::simulate_continuous(g, run.input);
  run.reduced = rtmor::simulate_continuous(gr, run.input);
  run.discrete = run.reduced;
  r.runs.push_back(run);
  r.metrics.push_back({"disp", "step(force)", "time_peak_relative", "reduced",
                       (run.reduced - run.full).cwiseAbs().maxCoeff(), 1e-3, false, ""});
  r.metrics.push_back({"all", "all", "hinf_relative", "reduced", 0.02, 0.05, true, ""});
  r.pass = false;
  return r;
}

}  // namespace

TEST_CASE("html report: standalone page with the plotting library and the data inlined") {
  CHECK(rtmor::dygraphs_script().find("Dygraph") != std::string_view::npos);
  // The library is inlined into a <script> element, which only "</script" could end early.
  CHECK(rtmor::dygraphs_script().find("</script") == std::string_view::npos);
  const std::string page = rtmor::html_report(lag_comparison(), "lag </script> test");
  CHECK(page.rfind("<!DOCTYPE html>", 0) == 0);
  // Nothing is fetched: no src= or href= to any resource.
  CHECK(page.find(" src=") == std::string::npos);
  CHECK(page.find("<link") == std::string::npos);
  // The title is escaped in HTML and in the JSON data.
  CHECK(page.find("lag &lt;/script&gt; test") != std::string::npos);
  CHECK(page.find("lag <\\/script> test") != std::string::npos);
}

TEST_CASE("html report: headless Chromium renders all plots with no script errors") {
  rtmor::test::TempDir dir;
  const auto html = dir / "report.html";
  rtmor::write_file_atomically(html, rtmor::html_report(lag_comparison(), "first-order lag"));
  const auto dom = rtmor::test::chromium_dump_dom(html);
  if (!dom) {
    MESSAGE("skipped: no Chromium at /usr/bin/chromium (install the `chromium` package)");
    return;
  }
  REQUIRE(dom->exit_code == 0);
  INFO("browser log: " << dom->err);
  CHECK(dom->out.find("data-errors=\"") == std::string::npos);
  // Bode magnitude and phase, HSV, time response and time error.
  CHECK(dom->out.find("data-plots=\"5\"") != std::string::npos);
  int canvases = 0;
  for (std::size_t pos = 0; (pos = dom->out.find("<canvas", pos)) != std::string::npos; ++pos)
    ++canvases;
  CHECK(canvases >= 5);
  CHECK(dom->out.find("FAIL") != std::string::npos);  // the verdict and the failing row
  CHECK(dom->err.find("Uncaught") == std::string::npos);
  // A screenshot for a person to look at, when asked for (RTMOR_REPORT_SCREENSHOT=path.png).
  if (const char* png = std::getenv("RTMOR_REPORT_SCREENSHOT")) {
    const auto shot = rtmor::test::chromium_screenshot(html, png, 1200, 2400);
    REQUIRE(shot.has_value());
    CHECK(shot->exit_code == 0);
  }
}
