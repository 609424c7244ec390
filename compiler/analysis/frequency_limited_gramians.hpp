// Frequency-limited Gramians (Gawronski–Juang) and their definite modification, for balanced
// truncation that spends its states on the frequency bands a rig excites.
//
// Purpose
//   For a stable continuous model (A, B, C) and bands Ω = ∪ [ω_lo, ω_hi] ⊂ [0, ∞] (rad/s; each
//   band counts with its mirror image [−ω_hi, −ω_lo], so that the Gramians are real), the
//   frequency-limited Gramians are
//
//     P_Ω = (1/2π) ∫_{±Ω} (jωI − A)⁻¹ B Bᵀ (jωI − A)⁻ᴴ dω = S_Ω P + P S_Ωᵀ,
//     Q_Ω = (1/2π) ∫_{±Ω} (jωI − A)⁻ᴴ Cᵀ C (jωI − A)⁻¹ dω = S_Ωᵀ Q + Q S_Ω,
//
//   with P, Q the ordinary Gramians and S_Ω = Σ_bands S(ω_hi) − S(ω_lo), where
//
//     S(ω) = (1/2π) ∫_{−ω}^{ω} (jνI − A)⁻¹ dν = (j/2π) · log((A + jωI)(A − jωI)⁻¹).
//
//   (For a scalar a: ∫ dν/(jν − a) = −j log(jν − a), which gives (j/2π) log((a + jω)/(a − jω)),
//   for a = −α < 0 the familiar arctan(ω/α)/π ∈ (0, 1/2).) S(0) = 0 and S(∞) = I/2, so the
//   band [0, ∞] gives P_Ω = P. S(ω) is real: the integrand at −ν is the conjugate of that at ν;
//   so S(ω) = −Im(log M)/(2π) with M = (A + jωI)(A − jωI)⁻¹ (log M itself is purely imaginary
//   in exact arithmetic, since conj(M) = M⁻¹).
//
//   P_Ω solves A P_Ω + P_Ω Aᵀ + W = 0 with W = S_Ω B Bᵀ + B Bᵀ S_Ωᵀ (S_Ω commutes with A),
//   which is indefinite in general: P_Ω need not be semidefinite, and truncating the balanced
//   realization of P_Ω, Q_Ω can give an unstable model (it does on the shipped washer from
//   order 48 on). The definite modification (S. Gugercin, A. C. Antoulas 2004; P. Benner,
//   P. Kürschner, J. Saak 2016, "FLBT with definite right-hand sides") replaces W by its
//   absolute value |W| = V |Λ| Vᵀ (W = V Λ Vᵀ): the modified Gramian P̃ solves
//   A P̃ + P̃ Aᵀ + B̃ B̃ᵀ = 0 with B̃ B̃ᵀ = |W|, hence is positive semidefinite and has a
//   square-root factor; likewise Q̃ with C̃ᵀ C̃ = |S_Ωᵀ Cᵀ C + Cᵀ C S_Ω|. Balanced truncation
//   of (A, B̃, C̃) keeps a stable A (Pernebo–Silverman), and the reduced model takes the
//   projection of (A, B, C) onto the same subspaces.
//
// Method
//   S(ω) by the principal matrix logarithm: M = (A − jωI)⁻¹(A + jωI) by one complex LU, and
//   log M by Eigen's unsupported MatrixFunctions (MatrixBase::log: complex Schur form of M,
//   Schur–Parlett over clusters of eigenvalues, inverse scaling and squaring with Padé
//   approximants on each cluster; Higham, "Functions of Matrices", SIAM 2008, ch. 9 and 11).
//   The principal branch is the right one: for Re a < 0 the eigenvalue (a + jω)/(a − jω) never
//   crosses the negative real axis as ω runs from 0 (where it is 1), since that needs a
//   purely imaginary a. |W| is formed without an n x n eigenproblem: W has rank at most 2m,
//   W = [F B] J [F B]ᵀ with F = S_Ω B, J = [0 I; I 0]; with [F B] = Q R (thin QR),
//   W = Q (R J Rᵀ) Qᵀ and the 2m x 2m eigenproblem R J Rᵀ = V Λ Vᵀ gives B̃ = Q V |Λ|^{1/2}.
//
// Numerical aspects
//   M's eigenvalues have modulus |a + jω|/|a − jω|: for a lightly damped pole near jω
//   (a band edge at a resonance) M is ill-conditioned, like the band edge itself; the
//   logarithm's real part is then large but cancels, and S keeps an absolute error of about
//   ε·κ(A − jωI). For slow poles (|a| ≪ ω) M's eigenvalues approach −1 from below the cut,
//   all on the same side, so the principal logarithm stays continuous. Cost: O(n³) complex
//   per finite band edge. Throws NumericalError when A has an eigenvalue on or right of the
//   imaginary axis (S_Ω and the Gramians do not exist) or when M cannot be formed.
#pragma once

#include <vector>

#include "analysis/hinf_norm.hpp"
#include "model/state_space.hpp"

namespace rtmor {

// S_Ω = Σ_bands S(ω_hi) − S(ω_lo) for a stable continuous A (any square form; the reduction
// passes the quasi-triangular Schur form of the stable part). Bands in rad/s, ω_hi may be ∞.
Matrix frequency_limited_operator(const Matrix& A, const std::vector<FrequencyBand>& bands);

// The Gawronski–Juang Gramian P_Ω = S_Ω P + P S_Ωᵀ of (A, B) formed as a matrix (dense, for
// checks and small models; the reduction uses the definite factors below instead).
Matrix frequency_limited_controllability_gramian(const Matrix& A, const Matrix& B,
                                                 const std::vector<FrequencyBand>& bands);

// X (n x k, k <= 2m) with X Xᵀ = |F Gᵀ + G Fᵀ| for F, G of n x m: the definite right-hand side
// of the modified Gramian. Controllability: F = S_Ω B, G = B; observability: F = S_Ωᵀ Cᵀ,
// G = Cᵀ (and C̃ = Xᵀ).
Matrix definite_rhs_factor(const Matrix& F, const Matrix& G);

}  // namespace rtmor
