// `rtmor compare` end to end: the shipped specs pass, a limit below the measured error fails
// and names the metric, bad input exits 2 with the place of the problem and writes nothing.
#include <doctest/doctest.h>

#include <fmt/format.h>
#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "io/model_folder.hpp"
#include "model/lattice_model.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using rtmor::test::run_command;
using rtmor::test::run_rtmor;
using rtmor::test::slurp;
using rtmor::test::TempDir;

namespace {

const std::string kSource = RTMOR_SOURCE_DIR;
const std::string kWasherSpec = kSource + "/models/washer_1dof/compile.yaml";

std::string shell_word(const std::filesystem::path& path) {
  return "'" + path.string() + "'";
}

// A spec of the shipped 1-DOF washer at the rig's 5 kHz with the given verify section.
std::filesystem::path washer_spec(const TempDir& dir, const std::string& verify) {
  const auto path = dir / "spec.yaml";
  std::ofstream(path) << "model: " << kSource << "/models/washer_1dof/washer_1dof\n"
                      << "inputs: [strut_force]\noutputs: [tub_disp]\n"
                      << "discretize: {sample_time: 2.0e-4, method: zoh}\n"
                      << "emit: {name: Washer1Dof, namespace: rig::washer}\n"
                      << "verify:\n"
                      << verify;
  return path;
}

// The largest value of a metric over every channel, signal and model of a JSON result.
double worst(const nlohmann::json& result, const std::string& metric) {
  double value = -1;
  for (const auto& m : result["metrics"]) {
    if (m["metric"] == metric)
      value = std::max(value, m["value"].get<double>());
  }
  return value;
}

// Checks the JSON of a passing shipped spec: pass, every record complete, and the three
// tolerance names of the issue limited and within their limits.
void check_passing_json(const nlohmann::json& json) {
  CHECK(json["pass"] == true);
  std::set<std::string> limited;
  for (const auto& m : json["metrics"]) {
    for (const char* key : {"channel", "signal", "metric", "value", "limit", "pass"})
      REQUIRE_MESSAGE(m.contains(key), key);
    CHECK(m["pass"] == true);
    if (!m["limit"].is_null()) {
      limited.insert(m["metric"].get<std::string>());
      CHECK(m["value"].get<double>() <= m["limit"].get<double>());
    }
  }
  for (const char* name : {"hinf_relative", "time_peak_relative", "magnitude_relative"})
    CHECK_MESSAGE(limited.count(name) == 1, name);
}

}  // namespace

TEST_CASE("rtmor compare: the shipped 1-DOF washer passes, with JSON, report and emitted code") {
  const TempDir dir;
  const auto json_path = dir / "out.json", html_path = dir / "report.html";
  const auto r = run_rtmor("compare " + shell_word(kWasherSpec) + " --json " +
                           shell_word(json_path) + " --report " + shell_word(html_path));
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("compare: PASS") != std::string::npos);
  CHECK(r.out.find("emitted code (d): Washer1Dof.hpp built") != std::string::npos);
  const auto json = nlohmann::json::parse(slurp(json_path));
  check_passing_json(json);
  // No reduction: the reduced model is the full one, so its errors are round-off or zero.
  CHECK(worst(json, "hinf_relative") <= 1e-12);
  // The double header is the zoh recursion of the discrete model to round-off: the mode is
  // undamped, so rounding accumulates without decaying, about N·ε for N = 10⁴ steps (5.6e-13
  // measured).
  CHECK(worst(json, "emitted_relative") >= 0.0);
  CHECK(worst(json, "emitted_relative") <= 1e-11);
  const std::string html = slurp(html_path);
  CHECK(html.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(html.find("<title>Washer1Dof</title>") != std::string::npos);  // the spec's emit.name
}

TEST_CASE("rtmor compare: the shipped multibody washer on its feet passes") {
  const TempDir dir;
  const auto json_path = dir / "out.json";
  const auto r =
      run_rtmor("compare '" + kSource + "/models/washer_multibody/feet/compile.yaml' --json " +
                shell_word(json_path));
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const auto json = nlohmann::json::parse(slurp(json_path));
  check_passing_json(json);
  // A real reduction (152 -> 35 states): the errors are there, not round-off.
  CHECK(worst(json, "hinf_relative") > 1e-4);
}

TEST_CASE("rtmor compare: a tolerance below the measured error exits 1 and names the metric") {
  const TempDir dir;
  const std::string signals = "  signals: [step, chirp]\n  duration: 1.0\n  band_hz: [0.5, 50]\n";
  // Measure first, with generous limits.
  auto spec =
      washer_spec(dir, signals + "  tolerances: {time_peak_relative: 1, hinf_relative: 1}\n");
  const auto measured = run_rtmor("compare " + shell_word(spec) + " --no-emitted --json " +
                                  shell_word(dir / "measured.json"));
  INFO(measured.out << measured.err);
  REQUIRE(measured.exit_code == 0);
  const double error =
      worst(nlohmann::json::parse(slurp(dir / "measured.json")), "time_peak_relative");
  // zoh at 5 kHz against the exact response of the continuous model to the held step and the
  // linearly interpolated chirp: small but not round-off.
  REQUIRE(error > 1e-9);

  spec = washer_spec(dir, signals + fmt::format("  tolerances: {{time_peak_relative: {:.6e}, "
                                                "hinf_relative: 1}}\n",
                                                0.5 * error));
  const auto r = run_rtmor("compare " + shell_word(spec) + " --no-emitted --json " +
                           shell_word(dir / "tight.json"));
  INFO(r.out << r.err);
  CHECK(r.exit_code == 1);
  CHECK(r.out.find("limits exceeded: time_peak_relative)") != std::string::npos);
  const auto json = nlohmann::json::parse(slurp(dir / "tight.json"));
  CHECK(json["pass"] == false);
  int failing = 0;
  for (const auto& m : json["metrics"]) {
    if (m["pass"] == false) {
      ++failing;
      CHECK(m["metric"] == "time_peak_relative");
      CHECK(m["model"] == "discrete");
      CHECK(m["value"].get<double>() > m["limit"].get<double>());
    }
  }
  CHECK(failing >= 1);
}

TEST_CASE("rtmor compare: failures say where, --summary keeps them and the worst per metric") {
  const TempDir dir;
  // A magnitude limit far below the zoh's error at 5 kHz fails; the band starts at 0.5 Hz.
  const auto spec = washer_spec(dir,
                                "  signals: [step, chirp]\n  duration: 1.0\n  band_hz: [0.5, 50]\n"
                                "  tolerances: {magnitude_relative: 1.0e-12, hinf_relative: 1}\n");
  const auto full =
      run_rtmor("compare " + shell_word(spec) + " --no-emitted --json " +
                shell_word(dir / "all.json") + " --report " + shell_word(dir / "report.html"));
  INFO(full.out << full.err);
  REQUIRE(full.exit_code == 1);
  const auto json = nlohmann::json::parse(slurp(dir / "all.json"));
  // Every failing metric names its worst frequency, inside the band; peak time metrics name a
  // time inside the run, and the row of the table shows the same place.
  int failing = 0;
  for (const auto& m : json["metrics"]) {
    const std::string name = m["metric"];
    if (name == "magnitude_relative" || name == "phase_deg") {
      REQUIRE(m.contains("worst_at_hz"));
      CHECK(m["worst_at_hz"].get<double>() >= 0.5 * (1 - 1e-12));
      CHECK(m["worst_at_hz"].get<double>() <= 50 * (1 + 1e-12));
    }
    if (name == "time_peak_relative" || name == "time_max_abs") {
      REQUIRE(m.contains("worst_at_s"));
      CHECK(m["worst_at_s"].get<double>() >= 0.0);
      CHECK(m["worst_at_s"].get<double>() < 1.0);
    }
    if (name == "time_rms" || name == "time_rms_relative")
      CHECK_FALSE((m.contains("worst_at_s") || m.contains("worst_at_hz")));
    if (m["pass"] == false) {
      ++failing;
      CHECK(name == "magnitude_relative");
      CHECK(full.out.find(fmt::format("FAIL    {:.4g} Hz", m["worst_at_hz"].get<double>())) !=
            std::string::npos);
    }
  }
  REQUIRE(failing >= 1);

  // --summary: the failing rows and, per metric name, the row of largest value (the union,
  // counted here from the JSON of every row).
  std::set<std::size_t> expected;
  std::map<std::string, std::size_t> worst_row;
  for (std::size_t i = 0; i < json["metrics"].size(); ++i) {
    const auto& m = json["metrics"][i];
    if (m["pass"] == false)
      expected.insert(i);
    const std::string name = m["metric"];
    const auto it = worst_row.find(name);
    if (it == worst_row.end() ||
        m["value"].get<double>() > json["metrics"][it->second]["value"].get<double>())
      worst_row[name] = i;
  }
  for (const auto& [name, row] : worst_row)
    expected.insert(row);
  const auto summary = run_rtmor("compare " + shell_word(spec) + " --no-emitted --summary");
  INFO(summary.out << summary.err);
  CHECK(summary.exit_code == 1);
  const auto header = summary.out.find("channel ");
  const auto footer = summary.out.find("\n(", header);
  REQUIRE(header != std::string::npos);
  REQUIRE(footer != std::string::npos);
  const std::string rows = summary.out.substr(header, footer - header);
  CHECK(static_cast<std::size_t>(std::count(rows.begin(), rows.end(), '\n')) == expected.size());
  CHECK(summary.out.find(fmt::format("({} of {} rows: the failing ones and the worst of each "
                                     "metric",
                                     expected.size(), json["metrics"].size())) !=
        std::string::npos);
  CHECK(summary.out.find("limits exceeded: magnitude_relative)") != std::string::npos);

  // The report's title is the spec's emit.name, not the model's folder or file name.
  const std::string html = slurp(dir / "report.html");
  CHECK(html.find("<title>Washer1Dof</title>") != std::string::npos);
  CHECK(html.find("<title>washer_1dof</title>") == std::string::npos);
}

TEST_CASE("rtmor compare: a recorded CSV input, and a bad row fails with its line number") {
  const TempDir dir;
  // 0.2 s of a ramp at the rig's period, as a rig log would hold it.
  std::string csv = "# rig log\ntime,strut_force\n";
  for (int k = 0; k <= 1000; ++k)
    csv += fmt::format("{:.4f},{}\n", k * 2.0e-4, 0.5 * k);
  std::ofstream(dir / "log.csv") << csv;
  const std::string verify =
      "  signals: [{csv: log.csv}]\n  tolerances: {time_peak_relative: 1e-2}\n";
  const auto spec = washer_spec(dir, verify);
  const auto good = run_rtmor("compare " + shell_word(spec) + " --no-emitted");
  INFO(good.out << good.err);
  CHECK(good.exit_code == 0);
  CHECK(good.out.find("csv(log.csv)") != std::string::npos);

  // Line 7 of the file: the fifth sample, a number with a typo.
  std::string bad = csv;
  const std::string row = "0.0008,2\n";
  REQUIRE(bad.find(row) != std::string::npos);
  bad.replace(bad.find(row), row.size(), "0.0008,2..0\n");
  std::ofstream(dir / "log.csv") << bad;
  const auto r =
      run_rtmor("compare " + shell_word(spec) + " --json " + shell_word(dir / "out.json") +
                " --report " + shell_word(dir / "out.html"));
  CHECK(r.exit_code == 2);
  CHECK(r.err.find((dir / "log.csv").string() + ":7:8: expected a finite number, found `2..0`") !=
        std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "out.json"));
  CHECK_FALSE(std::filesystem::exists(dir / "out.html"));

  // Sampled at another rate than the rig's: the error points at the spec's entry.
  std::string slow = "time,strut_force\n";
  for (int k = 0; k <= 100; ++k)
    slow += fmt::format("{:.3f},1\n", k * 1.0e-3);
  std::ofstream(dir / "log.csv") << slow;
  const auto rate = run_rtmor("compare " + shell_word(spec) + " --no-emitted");
  CHECK(rate.exit_code == 2);
  CHECK(rate.err.find(spec.string() + ":7:13: ") != std::string::npos);
  CHECK(rate.err.find("rig period discretize.sample_time = 0.0002 s") != std::string::npos);
}

TEST_CASE("rtmor compare: bad specs exit 2 with file and line, and write nothing") {
  const TempDir dir;
  auto spec = washer_spec(dir,
                          "  signals: [step]\n  tolerances: {hinf_relative: 1e-2}\n"
                          "  seed: 3\n");
  auto r = run_rtmor("compare " + shell_word(spec) + " --json " + shell_word(dir / "out.json"));
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(spec.string() + ":9:3: unknown key 'seed' in verify") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "out.json"));

  // A spec without verify has nothing to check: refused rather than passed.
  std::ofstream(dir / "plain.yaml") << "model: " << kSource << "/models/washer_1dof/washer_1dof\n"
                                    << "discretize: {sample_time: 2.0e-4}\nemit: {name: W}\n";
  r = run_rtmor("compare " + shell_word(dir / "plain.yaml"));
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("has no verify section") != std::string::npos);

  r = run_rtmor("compare " + shell_word(dir / "missing.yaml"));
  CHECK(r.exit_code == 2);
}

TEST_CASE("rtmor compare: emitted code skipped without a compiler, failing when it breaks") {
  const TempDir dir;
  const auto spec = washer_spec(dir,
                                "  signals: [step]\n  duration: 0.5\n"
                                "  tolerances: {time_peak_relative: 1e-2}\n");
  // No $CXX and no c++ on PATH: a notice, and the other models are still judged.
  auto r = run_command("env -u CXX PATH=/nonexistent '" + std::string(RTMOR_EXE) + "' compare " +
                       shell_word(spec));
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("emitted code (d): skipped, no C++ compiler found") != std::string::npos);
  CHECK(r.out.find("emitted_relative") == std::string::npos);

  // $CXX names the compiler; one that fails is a failed check, not a skipped one.
  r = run_command("CXX=false '" + std::string(RTMOR_EXE) + "' compare " + shell_word(spec));
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("`false` could not compile Washer1Dof.hpp") != std::string::npos);
  CHECK(r.out.find("limits exceeded: emitted_build)") != std::string::npos);

  // The compiler CMake found, as $CXX: built and checked.
  r = run_command("CXX='" + std::string(RTMOR_TEST_CXX) + "' '" + std::string(RTMOR_EXE) +
                  "' compare " + shell_word(spec));
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("emitted_relative") != std::string::npos);
}

TEST_CASE("rtmor compare: a 5 000-state sparse lattice against its reduced model, not densified") {
  // A 50 x 50 structural lattice (n = 5 000, rtmor-generate's model), damped enough that
  // hsv_tol 1e-5 gives a small reduced model whose errors are far below the limits, reduced on
  // the sparse path. The spec forces `path: sparse` (at this size the cost estimate might pick
  // the dense path), and the report must say the full model's responses came from its sparse
  // form: each of the 20 frequencies one LU, the time responses one LU for all 2 x 1000 steps.
  // A quarter of the benchmark's 20 000 states (23.7 s, 330 MB there; docs/performance.md,
  // "`rtmor compare` on large models") keeps the test to seconds, under the sanitizers too.
  const TempDir dir;
  const auto model = dir / "lattice";
  rtmor::LatticeParameters p;
  p.nx = 50;
  p.ny = 50;
  p.alpha = 10.0;
  p.beta = 5e-3;
  rtmor::write_model_folder(rtmor::lattice_model(p), model);
  const auto spec = dir / "spec.yaml";
  std::ofstream(spec) << "model: lattice\n"
                      << "reduce: {hsv_tol: 1.0e-5, path: sparse}\n"
                      << "discretize: {sample_time: 1.0e-3, method: zoh}\n"
                      << "emit: {name: Lattice, namespace: bench}\n"
                      << "verify:\n"
                      << "  signals: [step, chirp]\n"
                      << "  duration: 1.0\n"
                      << "  band_hz: [0.5, 40]\n"
                      << "  frequency_points: 20\n"
                      << "  tolerances: {hinf_relative: 1.0e-3, time_peak_relative: 2.0e-2,\n"
                      << "               magnitude_relative: 2.0e-2, dc_gain_relative: 1.0e-3}\n";
  const auto json_path = dir / "out.json";
  const auto r =
      run_rtmor("compare " + shell_word(spec) + " --no-emitted --json " + shell_word(json_path));
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("full 5000 states") != std::string::npos);
  CHECK(r.out.find("full model   sparse") != std::string::npos);
  CHECK(r.out.find("time         full = trapezoidal rule at the step 0.001 s") !=
        std::string::npos);
  const auto json = nlohmann::json::parse(slurp(json_path));
  CHECK(json["pass"] == true);
  bool band = false, time = false, dc = false;
  for (const auto& m : json["metrics"]) {
    if (m["metric"] == "hinf_relative")
      band = m["signal"] == "band";
    if (m["metric"] == "time_peak_relative") {
      time = true;
      CHECK(m["reference"].get<std::string>().find("trapezoidal rule") == 0);
    }
    if (m["metric"] == "dc_gain_relative")
      dc = true;
  }
  CHECK(band);
  CHECK(time);
  CHECK(dc);  // grounded: A is invertible, so G(0) exists
}
