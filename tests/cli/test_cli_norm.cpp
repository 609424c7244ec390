// `rtmor norm`: the three norms of a model, of its stable part when it has unstable poles, and
// the H∞ norm over a band, in text and JSON; closed forms throughout.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "io/model_folder.hpp"
#include "model/state_space.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using rtmor::test::run_rtmor;

namespace {

// G(s) = 9/(s² + 0.6 s + 9) (ζ = 0.1, w0 = 3 rad/s), optionally with an unstable 1/(s - 2)
// added on a second state block.
rtmor::StateSpace resonance(bool with_unstable_pole) {
  const rtmor::Index n = with_unstable_pole ? 3 : 2;
  rtmor::StateSpace g;
  g.A = rtmor::Matrix::Zero(n, n);
  g.A.topLeftCorner(2, 2) << 0.0, 1.0, -9.0, -0.6;
  g.B = rtmor::Matrix::Zero(n, 1);
  g.B(1, 0) = 9.0;
  g.C = rtmor::Matrix::Zero(1, n);
  g.C(0, 0) = 1.0;
  if (with_unstable_pole) {
    g.A(2, 2) = 2.0;
    g.B(2, 0) = 1.0;
    g.C(0, 2) = 1.0;
  }
  g.D = rtmor::Matrix::Zero(1, 1);
  rtmor::fill_default_names(g);
  return g;
}

const double kZeta = 0.1, kW0 = 3.0;
const double kPeak = 1.0 / (2.0 * kZeta * std::sqrt(1.0 - kZeta * kZeta));
const double kPeakFrequency = kW0 * std::sqrt(1.0 - 2.0 * kZeta * kZeta);

}  // namespace

TEST_CASE("rtmor norm --json: H-infinity with its peak in rad/s and Hz, H2, Hankel") {
  rtmor::test::TempDir dir;
  rtmor::write_model_folder(resonance(false), dir / "m");
  const auto r = run_rtmor("norm --json '" + (dir / "m").string() + "'");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["part"] == "whole");
  CHECK(j["unstable_states"] == 0);
  CHECK(j["hinf"]["value"].get<double>() == doctest::Approx(kPeak).epsilon(1e-12));
  CHECK(j["hinf"]["frequency_rad_s"].get<double>() ==
        doctest::Approx(kPeakFrequency).epsilon(1e-9));
  CHECK(j["hinf"]["frequency_hz"].get<double>() ==
        doctest::Approx(kPeakFrequency / (2.0 * std::numbers::pi)).epsilon(1e-9));
  CHECK(j["h2"].get<double>() == doctest::Approx(std::sqrt(kW0 / (4.0 * kZeta))).epsilon(1e-12));
  // The Hankel norm σ₁ obeys σ₁ ≤ ‖G‖∞ ≤ 2(σ₁ + σ₂) ≤ 4σ₁ for two states.
  const double hankel = j["hankel"].get<double>();
  CHECK(hankel < kPeak);
  CHECK(hankel > kPeak / 4.0);
}

TEST_CASE("rtmor norm: one norm only, a band in Hz, the stable part of an unstable model") {
  rtmor::test::TempDir dir;
  rtmor::write_model_folder(resonance(true), dir / "u");
  const std::string folder = "'" + (dir / "u").string() + "'";
  auto r = run_rtmor("norm --hinf --json " + folder);
  REQUIRE(r.exit_code == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["part"] == "stable");
  CHECK(j["unstable_states"] == 1);
  CHECK(j["hinf"]["value"].get<double>() == doctest::Approx(kPeak).epsilon(1e-12));
  CHECK_FALSE(j.contains("h2"));
  CHECK_FALSE(j.contains("hankel"));
  // 1..2 Hz lies above the 0.48 Hz peak: the gain falls, so the band's lower edge.
  r = run_rtmor("norm --hinf --band 1 2 --json " + folder);
  REQUIRE(r.exit_code == 0);
  j = nlohmann::json::parse(r.out);
  const double w = 2.0 * std::numbers::pi;
  CHECK(j["hinf"]["frequency_hz"].get<double>() == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(j["hinf"]["value"].get<double>() ==
        doctest::Approx(9.0 / std::hypot(9.0 - w * w, 0.6 * w)).epsilon(1e-12));
  CHECK(j["hinf"]["band_hz"] == nlohmann::json::array({1.0, 2.0}));
  // Text: the set-aside states are said, with why the whole model's norms are infinite.
  r = run_rtmor("norm " + folder);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("stable part (1 marginal/unstable states set aside") != std::string::npos);
  CHECK(r.out.find("hinf             ") != std::string::npos);
  CHECK(r.out.find("rad/s") != std::string::npos);
}

TEST_CASE("rtmor norm: an empty or inverted band is refused naming --band") {
  rtmor::test::TempDir dir;
  rtmor::write_model_folder(resonance(false), dir / "m");
  const auto r = run_rtmor("norm --band 5 1 '" + (dir / "m").string() + "'");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--band") != std::string::npos);
  CHECK(r.err.find("must lie below") != std::string::npos);
  const auto negative = run_rtmor("norm --band -1 1 '" + (dir / "m").string() + "'");
  CHECK(negative.exit_code == 2);
}
