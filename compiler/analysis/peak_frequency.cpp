#include "analysis/peak_frequency.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rtmor {
namespace {

constexpr double kFirstStep = 1e-7;   // of ω₀: the level set leaves ω₀ at least this close
constexpr double kStepGrowth = 4.0;   // bracket growth factor per attempt
constexpr double kLargestStep = 0.5;  // of ω₀: farther away is another peak
constexpr double kBracketTolerance = 1e-13;  // relative width of the final bracket
constexpr int kMaxSteps = 200;

}  // namespace

PeakFrequency refine_peak_frequency(const FrequencyResponse& response, double omega0, double low,
                                    double high) {
  const auto at0 = response.gain_and_slope(omega0);
  PeakFrequency out{omega0, at0.gain, false};
  if (!(omega0 > 0.0) || !std::isfinite(omega0))
    return out;

  // Grow a bracket a < b with slope(a) > 0 > slope(b) around ω₀.
  double a = omega0, b = omega0, sa = at0.slope, sb = at0.slope;
  for (double step = kFirstStep; step <= kLargestStep; step *= kStepGrowth) {
    if (!(sa > 0.0)) {
      a = std::max(low, omega0 * (1.0 - step));
      sa = response.gain_and_slope(a).slope;
    }
    if (!(sb < 0.0)) {
      b = std::min(high, omega0 * (1.0 + step));
      sb = response.gain_and_slope(b).slope;
    }
    if (sa > 0.0 && sb < 0.0)
      break;
  }
  if (!(sa > 0.0 && sb < 0.0))
    return out;

  // Illinois regula falsi, safeguarded by bisection.
  int side = 0;  // which end the last two steps replaced: halve the other end's slope
  for (int i = 0; i < kMaxSteps && b - a > kBracketTolerance * b; ++i) {
    const double width = b - a;
    double x = b - sb * (b - a) / (sb - sa);
    if (!(x > a && x < b))
      x = 0.5 * (a + b);
    const double sx = response.gain_and_slope(x).slope;
    if (sx == 0.0) {
      a = b = x;
      break;
    }
    if (sx > 0.0) {
      a = x;
      sa = sx;
      if (side == -1)
        sb *= 0.5;
      side = -1;
    } else {
      b = x;
      sb = sx;
      if (side == 1)
        sa *= 0.5;
      side = 1;
    }
    if (b - a > 0.5 * width) {  // the secant crept: bisect once
      const double m = 0.5 * (a + b);
      const double sm = response.gain_and_slope(m).slope;
      if (sm > 0.0) {
        a = m;
        sa = sm;
      } else {
        b = m;
        sb = sm;
      }
      side = 0;
    }
  }
  const double omega = 0.5 * (a + b);
  const double gain = response.gain(omega);
  // At a flat peak both gains agree to round-off; the root of the slope is the better frequency
  // as long as its gain is not measurably lower.
  if (gain >= out.gain * (1.0 - 8.0 * std::numeric_limits<double>::epsilon())) {
    out.frequency = omega;
    out.gain = std::max(gain, out.gain);
    out.refined = true;
  }
  return out;
}

}  // namespace rtmor
