#include "emit/kept_modes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>

#include "analysis/modes.hpp"
#include "analysis/poles.hpp"

namespace rtmor {
namespace {

struct ClassifiedMode {
  Mode mode;
  PoleClass kind = PoleClass::kStable;
  bool real = false;
};

std::string mark(PoleClass kind) {
  switch (kind) {
    case PoleClass::kStable:
      return "";
    case PoleClass::kMarginal:
      return " (marginal: undamped)";
    case PoleClass::kUnstable:
      return " (unstable)";
  }
  return "";
}

}  // namespace

std::vector<std::string> kept_modes_lines(const Matrix& A, double sample_time) {
  const bool discrete = sample_time > 0.0;
  const Eigen::VectorXcd eigenvalues = poles(A);
  const double radius = marginal_round_off_radius(A, discrete);
  Index at_origin = 0;  // eigenvalues (not pairs) at s = 0, or z = 1
  std::vector<ClassifiedMode> modes;
  for (const auto& pole : eigenvalues) {
    const PoleClass kind = classify_pole(pole, discrete, kDefaultStabilityMargin, radius);
    const double from_origin = discrete ? std::abs(pole - 1.0) : std::abs(pole);
    if (kind == PoleClass::kMarginal && from_origin <= std::max(radius, kDefaultStabilityMargin)) {
      ++at_origin;
      continue;
    }
    if (pole.imag() < 0.0)
      continue;  // the pair is listed once, by its member with Im >= 0
    ClassifiedMode entry;
    entry.mode = modes_of(Eigen::VectorXcd::Constant(1, pole), sample_time).front();
    entry.kind = kind;
    entry.real = pole.imag() == 0.0;
    modes.push_back(entry);
  }
  std::stable_sort(modes.begin(), modes.end(), [](const auto& a, const auto& b) {
    if (a.mode.freq_hz != b.mode.freq_hz)
      return a.mode.freq_hz < b.mode.freq_hz;
    return a.mode.damping < b.mode.damping;
  });
  Index pairs = 0, reals = 0;
  for (const auto& entry : modes)
    (entry.real ? reals : pairs) += 1;

  std::vector<std::string> lines;
  lines.push_back(fmt::format(
      "{}, {} states:",
      discrete ? "Modes of the discrete model (its poles z as s = ln(z) / T)"
               : "Kept modes of the reduced continuous model (the eigenvalues of its A)",
      A.rows()));
  lines.push_back(
      fmt::format("  {} complex pairs (natural frequency, damping ratio), {} real "
                  "poles, {} at s = 0.",
                  pairs, reals, at_origin));
  if (at_origin > 0)
    lines.push_back(fmt::format("  {} at s = 0: rigid-body modes or integrators (marginal)",
                                at_origin == 1 ? "1 pole" : fmt::format("{} poles", at_origin)));
  Index number = 0;
  for (const auto& entry : modes) {
    ++number;
    const std::complex<double> s = entry.mode.pole;
    if (entry.real) {
      lines.push_back(fmt::format("  {:>3}  real pole s = {:.6g} 1/s{}", number, s.real(),
                                  s.real() < 0.0
                                      ? fmt::format(" (time constant {:.4g} s)", -1.0 / s.real())
                                      : mark(entry.kind)));
    } else {
      lines.push_back(fmt::format(
          "  {:>3}  {:.6g} Hz, damping ratio {:.4g}{}", number, entry.mode.freq_hz,
          entry.kind == PoleClass::kMarginal ? 0.0 : entry.mode.damping, mark(entry.kind)));
    }
  }
  return lines;
}

}  // namespace rtmor
