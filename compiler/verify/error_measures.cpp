#include "verify/error_measures.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

namespace rtmor {

TimeErrors time_errors(const Vector& full, const Vector& other, double peak_floor) {
  TimeErrors e;
  const Vector diff = other - full;
  e.max_abs = diff.cwiseAbs().maxCoeff(&e.worst);
  e.rms = std::sqrt(diff.squaredNorm() / static_cast<double>(diff.size()));
  e.peak = full.cwiseAbs().maxCoeff();
  const double denominator = std::max(e.peak, peak_floor);
  e.peak_relative = denominator > 0 ? e.max_abs / denominator : (e.max_abs > 0 ? INFINITY : 0.0);
  e.rms_relative = denominator > 0 ? e.rms / denominator : (e.rms > 0 ? INFINITY : 0.0);
  return e;
}

FrequencyErrors frequency_errors(const Eigen::VectorXcd& full, const Eigen::VectorXcd& other) {
  FrequencyErrors e;
  const double floor = kMagnitudeFloor * full.cwiseAbs().maxCoeff();
  for (Index i = 0; i < full.size(); ++i) {
    const double magnitude = std::abs(full(i));
    const double denominator = std::max(magnitude, floor);
    const double error = std::abs(std::abs(other(i)) - magnitude);
    const double relative = denominator > 0 ? error / denominator : (error > 0 ? INFINITY : 0.0);
    if (relative > e.magnitude_relative) {
      e.magnitude_relative = relative;
      e.magnitude_worst = i;
    }
    if (magnitude >= floor && magnitude > 0) {
      const double phase = std::abs(std::arg(other(i) / full(i))) * 180.0 / std::numbers::pi;
      // The first frequency above the floor counts even with phase 0; a NaN never does.
      if (e.phase_worst < 0 ? phase >= e.phase_deg : phase > e.phase_deg) {
        e.phase_deg = phase;
        e.phase_worst = i;
      }
    }
  }
  return e;
}

}  // namespace rtmor
