// The verify section of the compile spec (docs/spec.md): what it reads and what it refuses.
#include <doctest/doctest.h>

#include <fstream>

#include "io/expect_input_error.hpp"
#include "pipeline/spec.hpp"
#include "support/temp_dir.hpp"

namespace {

const std::string kModel = std::string(RTMOR_SOURCE_DIR) + "/models/two_mass_chain";

// A spec for the shipped two-mass chain at 1 kHz whose verify section is `verify` (the text
// after "verify:", starting on line 5 of the file).
std::filesystem::path write_spec(const rtmor::test::TempDir& dir, const std::string& verify) {
  const auto path = dir / "spec.yaml";
  std::ofstream(path) << "model: " << kModel << "\n"
                      << "discretize: {sample_time: 1.0e-3, method: zoh}\n"
                      << "emit: {name: Chain}\n"
                      << "# line 4\n"
                      << "verify:" << verify << "\n";
  return path;
}

void expect_error(const std::string& verify, long line, long column, const std::string& part) {
  const rtmor::test::TempDir dir;
  const auto path = write_spec(dir, verify);
  rtmor::test::expect_input_error([&] { rtmor::load_compile_spec(path); }, path.string(),
                                  {line, column, part});
}

}  // namespace

TEST_CASE("verify spec: every key is read") {
  const rtmor::test::TempDir dir;
  const auto path = write_spec(dir, R"(
  signals: [step, impulse, chirp, noise, {csv: logs/rig.csv}]
  duration: 1.5
  band_hz: [0.1, 200]
  frequency_points: 50
  noise_seed: 7
  tolerances: {hinf_relative: 1e-2, time_peak_relative: 2e-2, magnitude_relative: 3e-2,
               phase_deg: 4, dc_gain_relative: 5e-3, emitted_relative: 1e-9})");
  const auto spec = rtmor::load_compile_spec(path);
  REQUIRE(spec.verify);
  const auto& v = *spec.verify;
  REQUIRE(v.signals.size() == 5);
  CHECK(v.signals[0].kind == rtmor::SignalKind::kStep);
  CHECK(v.signals[1].kind == rtmor::SignalKind::kImpulse);
  CHECK(v.signals[2].kind == rtmor::SignalKind::kChirp);
  CHECK(v.signals[3].kind == rtmor::SignalKind::kNoise);
  CHECK(v.signals[4].kind == rtmor::SignalKind::kRecorded);
  // Relative to the spec's folder, not to the working directory.
  CHECK(v.signals[4].csv == dir.path() / "logs/rig.csv");
  CHECK(v.signals[4].at.line == 6);
  CHECK(v.duration == 1.5);
  CHECK(v.band_min_hz == 0.1);
  CHECK(v.band_max_hz == 200.0);
  CHECK(v.frequency_points == 50);
  CHECK(v.noise_seed == 7);
  CHECK(v.tolerances.size() == 6);
  CHECK(v.tolerances.at("hinf_relative") == 1e-2);
  CHECK(v.tolerances.at("time_peak_relative") == 2e-2);
  CHECK(v.tolerances.at("magnitude_relative") == 3e-2);
  CHECK(v.tolerances.at("phase_deg") == 4.0);
  CHECK(v.tolerances.at("dc_gain_relative") == 5e-3);
  CHECK(v.tolerances.at("emitted_relative") == 1e-9);
  // verify does not shape the generated code, so it is not in the provenance options.
  for (const auto& [key, value] : spec.options)
    CHECK(key.rfind("verify", 0) == std::string::npos);
}

TEST_CASE("verify spec: defaults, and a spec without verify has none") {
  const rtmor::test::TempDir dir;
  auto spec = rtmor::load_compile_spec(write_spec(dir, " {tolerances: {hinf_relative: 0.1}}"));
  REQUIRE(spec.verify);
  CHECK(spec.verify->signals.empty());  // compare_models' default: step, chirp, noise
  CHECK(spec.verify->duration == 2.0);
  CHECK(spec.verify->band_min_hz == 0.01);
  CHECK(spec.verify->band_max_hz == 100.0);

  std::ofstream(dir / "plain.yaml") << "model: " << kModel << "\n"
                                    << "discretize: {sample_time: 1.0e-3}\nemit: {name: C}\n";
  CHECK_FALSE(rtmor::load_compile_spec(dir / "plain.yaml").verify);
}

TEST_CASE("verify spec: errors name the line, the column and what was expected") {
  expect_error("\n  signals: [step]\n  tolerance: {hinf_relative: 1e-2}", 7, 3,
               "unknown key 'tolerance' in verify; expected one of: signals, duration, band_hz, "
               "tolerances");
  expect_error("\n  tolerances: {hinf_relative: 1e-2, time_peak: 1e-2}", 6, 37,
               "unknown key 'time_peak' in verify.tolerances; expected one of: hinf_relative, "
               "time_peak_relative, magnitude_relative");
  expect_error("\n  tolerances: {hinf_relative: -1e-2}", 6, 31,
               "'verify.tolerances.hinf_relative' must be > 0");
  expect_error("\n  tolerances: {hinf_relative: lots}", 6, 31,
               "'verify.tolerances.hinf_relative' must be a finite number");
  expect_error("\n  signals: [step]", 6, 3, "verify needs tolerances");
  expect_error("\n  tolerances: {}", 6, 15, "must set at least one limit");
  expect_error("\n  signals: [step, sweep]\n  tolerances: {hinf_relative: 1}", 6, 19,
               "verify.signals entries are step, impulse, chirp, noise or {csv: file}, got "
               "'sweep'");
  expect_error("\n  signals: [step, step]\n  tolerances: {hinf_relative: 1}", 6, 19,
               "lists 'step' twice");
  expect_error("\n  signals: [{csv: a.csv, rate: 5}]\n  tolerances: {hinf_relative: 1}", 6, 26,
               "unknown key 'rate' in a verify.signals entry; expected one of: csv");
  expect_error("\n  signals: []\n  tolerances: {hinf_relative: 1}", 6, 12,
               "verify.signals must be a non-empty list");
  expect_error("\n  duration: 0\n  tolerances: {hinf_relative: 1}", 6, 13,
               "'verify.duration' must be > 0");
  expect_error("\n  band_hz: [10, 1]\n  tolerances: {hinf_relative: 1}", 6, 12, "low < high");
  expect_error("\n  band_hz: 10\n  tolerances: {hinf_relative: 1}", 6, 12,
               "verify.band_hz must be a list [low, high]");
  // The rig period is 1 ms: Nyquist 500 Hz.
  expect_error("\n  band_hz: [1, 600]\n  tolerances: {hinf_relative: 1}", 6, 12,
               "below the Nyquist frequency 1/(2*sample_time) = 500 Hz");
  expect_error(" [step]", 5, 9, "verify must be a mapping with the keys signals, duration");
}

TEST_CASE("verify spec: count-like keys have upper limits, checked before any work") {
  // Before: 10^8 frequency points took 5.8 GB, then std::bad_alloc.
  expect_error("\n  frequency_points: 100000000\n  tolerances: {hinf_relative: 1}", 6, 21,
               "verify.frequency_points is 100000000, above the limit of 100000");
  const rtmor::test::TempDir dir;
  CHECK(rtmor::load_compile_spec(
            write_spec(dir, "\n  frequency_points: 100000\n  tolerances: {hinf_relative: 1}"))
            .verify->frequency_points == 100000);
  // 10^5 s at the 1 ms rig period: 10^8 samples per signal.
  expect_error("\n  duration: 1.0e5\n  tolerances: {hinf_relative: 1}", 6, 13,
               "verify.duration 100000 s at the rig period 0.001 s is 1e+08 samples per signal, "
               "above the limit of 10000000");
  CHECK(rtmor::load_compile_spec(
            write_spec(dir, "\n  duration: 1.0e4\n  tolerances: {hinf_relative: 1}"))
            .verify->duration == 1.0e4);
}

TEST_CASE("spec: a key given twice is an error at the second, naming the first") {
  expect_error(
      "\n  tolerances: {hinf_relative: 1}\n  duration: 1\n  tolerances: {dc_gain_relative: 1}", 8,
      3, "key 'tolerances' appears twice in verify (first at line 6, column 3)");
  const rtmor::test::TempDir dir;
  const auto path = dir / "spec.yaml";
  std::ofstream(path) << "model: " << kModel << "\nemit: {name: Chain}\nmodel: other\n";
  rtmor::test::expect_input_error([&] { rtmor::load_compile_spec(path); }, path.string(),
                                  {3, 1,
                                   "key 'model' appears twice in the spec (first at line 1, "
                                   "column 1)"});
}
