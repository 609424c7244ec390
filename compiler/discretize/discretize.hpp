// Discrete-time equivalents of a continuous linear model, for a rig that steps at period T.
//
// Given x' = A x + B u, y = C x + D u (continuous) and a period T > 0, each method returns
// x[k+1] = Ad x[k] + Bd u[k], y[k] = Cd x[k] + Dd u[k] with sample_time T and the same names:
//
//   zoh      zero-order hold: u is held constant over each period. Exact for piecewise-constant
//            inputs. Ad = e^{AT}, Bd = ∫₀ᵀ e^{Aτ} dτ B, Cd = C, Dd = D (discretize_zoh).
//   foh      first-order (triangle) hold: u is interpolated linearly between samples. Exact for
//            piecewise-linear inputs; the result has a D term and a changed state (discretize_foh).
//   tustin   bilinear transform s = (2/T)(z-1)/(z+1) (discretize_tustin).
//   prewarp  bilinear transform s = (ω₀/tan(ω₀T/2))(z-1)/(z+1), which makes the discrete
//            frequency response equal the continuous one exactly at ω₀ = 2π·prewarp_hz.
//
// References: G. F. Franklin, J. D. Powell, M. L. Workman, "Digital Control of Dynamic Systems",
// 3rd ed., 1998, §4.3 (zoh), §6.3 (triangle hold), §6.3.3 (bilinear with prewarping).
#pragma once

#include <string>

#include "model/state_space.hpp"

namespace rtmor {

enum class DiscretizationMethod { kZoh, kFoh, kTustin, kPrewarp };

struct DiscretizationOptions {
  DiscretizationMethod method = DiscretizationMethod::kZoh;
  double sample_time = 0.0;  // seconds, > 0
  double prewarp_hz = 0.0;   // kPrewarp only: 0 < prewarp_hz < 1/(2T)
};

// Zero-order hold. Method: one matrix exponential of the augmented matrix
//   exp([[A, B], [0, 0]] T) = [[Ad, Bd], [0, I]]     (Van Loan, IEEE TAC 23(3), 1978),
// which avoids inverting A (A is singular for rigid-body modes). The exponential is
// balanced_exponential (discretize/matrix_exponential.hpp: Parlett–Reinsch balancing, then
// Eigen's scaling and squaring Padé; NumericalError beyond its accuracy limit or on overflow).
StateSpace discretize_zoh(const StateSpace& model, double sample_time);

// Triangle (non-causal first-order) hold. Method: with Φ, Γ₁, Γ₂ from one exponential
//   exp([[A, B, 0], [0, 0, I/T], [0, 0, 0]] T) = [[Φ, Γ₁, Γ₂], [0, I, I], [0, 0, I]],
// Γ₁ = ∫₀ᵀ e^{A(T-τ)} B dτ, Γ₂ = ∫₀ᵀ e^{A(T-τ)} B τ/T dτ, the exact sampled response to a
// linearly interpolated input is x[k+1] = Φ x[k] + (Γ₁ - Γ₂) u[k] + Γ₂ u[k+1]. The state change
// ξ = x - Γ₂ u makes it causal:
//   Ad = Φ, Bd = Γ₁ + (Φ - I) Γ₂, Cd = C, Dd = D + C Γ₂,
// so the discrete state ξ[k] is x(kT) - Γ₂ u[k], not the continuous state itself.
StateSpace discretize_foh(const StateSpace& model, double sample_time);

// The three blocks of the triangle-hold exponential above, Φ, Γ₁ and Γ₂, for callers that need
// the continuous state itself (verify/time_response.hpp starts from x(0) = 0, which the
// discrete state ξ = x - Γ₂u of discretize_foh does not express).
struct TriangleHold {
  Matrix phi, gamma1, gamma2;
};
TriangleHold triangle_hold(const Matrix& A, const Matrix& B, double sample_time);

// Bilinear transform s = α (z-1)/(z+1) with α = 2/T (prewarp_rad_s == 0) or
// α = ω₀ / tan(ω₀T/2) (prewarp at ω₀ = prewarp_rad_s). With M = (I - A/α)⁻¹:
//   Ad = M (I + A/α), Bd = (2/α) M B, Cd = C M, Dd = D + C M B / α,
// so that Cd (zI - Ad)⁻¹ Bd + Dd = C (s(z) I - A)⁻¹ B + D. M is applied through LU
// factorizations with partial pivoting of (I - A/α) and its transpose (never forming M), which
// are singular only when A has the eigenvalue α (a pole on the positive real axis at 2/T: then
// NumericalError).
StateSpace discretize_tustin(const StateSpace& model, double sample_time, double prewarp_rad_s);

// Dispatches on options.method; checks that the model is continuous and the options valid
// (InputError at `source`: "sample_time must be > 0", "prewarp_hz must be in (0, Nyquist)"),
// and that the result is right: NumericalError when a zoh/foh exponential is beyond its
// accuracy limit or overflows (discretize/matrix_exponential.hpp), or any entry of the result
// is not finite, each message naming the method, the step, the matrix and what to try.
StateSpace discretize(const StateSpace& model, const DiscretizationOptions& options,
                      const std::string& source);

// Method names as the CLI and specs spell them: "zoh", "foh", "tustin", "prewarp".
// Returns false for any other name.
bool parse_discretization_method(const std::string& name, DiscretizationMethod& method);
std::string to_string(DiscretizationMethod method);

}  // namespace rtmor
