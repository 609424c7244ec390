// Poles of a state-space model and their classification as stable, marginal or unstable.
//
// Continuous time, with margin a (default 1e-8), for a pole λ and s = max(1, |λ|):
//   stable    Re λ < -a·s
//   marginal  |Re λ| <= a·s       (rigid-body modes, integrators, undamped modes)
//   unstable  Re λ >  a·s
// Discrete time, the same test on |z| - 1:  stable |z| < 1 - a·s, marginal ||z| - 1| <= a·s.
// The relative scale s makes the test independent of the units of time for fast poles and keeps
// an absolute floor a near the origin, where eigenvalues of a singular A land within round-off
// of zero (about ε·‖A‖), which must count as marginal, not as stable or unstable.
//
// Rigid-body modes need more than that floor. A free body contributes a zero eigenvalue in a
// Jordan block of size 2 (position and velocity), and a backward-stable eigensolver returns the
// eigenvalues of A + ΔA with ‖ΔA‖ ≈ ε‖A‖: a defective eigenvalue of index 2 moves by
// O(√(ε‖A‖)), not O(ε‖A‖) (Golub & Van Loan, Matrix Computations, 4th ed., §7.2.2). For the
// free-floating washer its 14 rigid-body poles come back scattered on a circle of radius 1.2e-6
// around 0, half of them with Re λ ≈ -5e-7, far beyond the margin. So every pole within the
// round-off radius
//
//     ρ = 100·√(ε‖Â‖₁),   Â = D⁻¹AD balanced by diagonal scaling (analysis/equilibration.hpp),
//
// of the origin (of z = 1 in discrete time, with Â - I) counts as marginal whatever its real
// part. Balancing makes ρ independent of the state units, as the eigensolvers' error is
// (‖Â‖₁ = 3.4e3 for the washer against ‖A‖₁ = 7e6). The constant of the √ law depends on how
// well conditioned the Jordan chains are; it is 1.4 for the washer, and 100 leaves two orders of
// headroom while ρ = 8.7e-5 stays five orders below its lowest flexible mode (10 rad/s). The
// rule's cost is small and one-sided: a genuinely stable pole inside ρ (a time constant beyond
// 1/ρ, hours for a structural model) is kept exactly by the reducer instead of being truncated,
// while a rigid-body pole misread as stable would poison the Gramians.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <optional>
#include <string>

#include "model/state_space.hpp"

namespace rtmor {

inline constexpr double kDefaultStabilityMargin = 1e-8;

enum class PoleClass { kStable, kMarginal, kUnstable };

struct PoleCounts {
  Index stable = 0, marginal = 0, unstable = 0;
};

// Eigenvalues of A (unsorted, as the QR algorithm returns them).
Eigen::VectorXcd poles(const Matrix& A);

// ρ = 100·√(ε‖Â‖₁) above: the radius around s = 0 (continuous) or z = 1 (discrete, where
// Â - I is used) inside which computed eigenvalues of A are indistinguishable from a defective
// marginal eigenvalue of index 2.
double marginal_round_off_radius(const Matrix& A, bool discrete);

// The class of one pole; `round_off_radius` is ρ above (0 disables the rule).
PoleClass classify_pole(std::complex<double> pole, bool discrete, double margin,
                        double round_off_radius = 0.0);

// Which poles a reduction counts as stable (the part it may reduce; the others are kept
// exactly): by the relative margin above, or, when `boundary` is set, by SLICOT's absolute
// ALPHA (AB09MD, AB09ED): stable means Re λ < α (continuous; α <= 0) or |z| < α (discrete;
// 0 <= α <= 1), the boundary itself excluded. α = -1e-8 makes slow poles (time constants above
// 1e8 s) count as not stable; α = -0.6 keeps every pole right of -0.6 exactly. The round-off
// radius ρ above applies either way: a pole that close to a rigid-body mode is one.
struct StabilityRegion {
  double margin = kDefaultStabilityMargin;
  std::optional<double> boundary;  // α; the margin is then unused

  // "stability margin 1e-08", "stability boundary Re(p) < -0.6" (discrete: |p| < 0.9).
  std::string description(bool discrete) const;
};

// With a boundary: kStable inside it, else kMarginal or kUnstable by the margin's rule (a pole
// between α and the axis that the margin calls stable is reported as marginal: kept).
PoleClass classify_pole(std::complex<double> pole, bool discrete, const StabilityRegion& region,
                        double round_off_radius = 0.0);

PoleCounts count_poles(const Eigen::VectorXcd& poles, bool discrete, double margin,
                       double round_off_radius = 0.0);

}  // namespace rtmor
