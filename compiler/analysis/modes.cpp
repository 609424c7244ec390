#include "analysis/modes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rtmor {

std::vector<Mode> modes_of(const Eigen::VectorXcd& poles, double sample_time) {
  std::vector<Mode> modes;
  for (const auto& pole : poles) {
    // One entry per conjugate pair: drop the member with negative imaginary part.
    if (pole.imag() < 0.0)
      continue;
    std::complex<double> lambda = pole;
    if (sample_time > 0.0)
      lambda = std::log(pole) / sample_time;
    const double magnitude = std::abs(lambda);
    Mode mode;
    mode.pole = lambda;
    mode.freq_hz = magnitude / (2.0 * std::numbers::pi);
    // "+ 0.0" turns the -0 of an undamped mode into 0 for printing.
    mode.damping = magnitude > 0.0 ? -lambda.real() / magnitude + 0.0 : 0.0;
    modes.push_back(mode);
  }
  std::sort(modes.begin(), modes.end(), [](const Mode& a, const Mode& b) {
    if (a.freq_hz != b.freq_hz)
      return a.freq_hz < b.freq_hz;
    return a.damping < b.damping;
  });
  return modes;
}

}  // namespace rtmor
