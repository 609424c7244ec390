// e^M for the augmented matrices of zoh and foh, computed on a balanced similarity, and refused
// when the result would be wrong.
//
// Method: M is first balanced, B = D⁻¹ M D with D diagonal holding powers of 2 chosen by the
// Parlett–Reinsch iteration so that each row and column pair have comparable 1-norms (Parlett &
// Reinsch, Numer. Math. 13, 1969; the radix-2 scaling is exact). Then e^M = D e^B D⁻¹, with e^B
// from Eigen's MatrixFunctions module (unsupported/Eigen/MatrixFunctions: scaling and squaring
// with a [13/13] Padé approximant, Higham, SIAM J. Matrix Anal. Appl. 26(4), 2005).
//
// Why balance: a mechanical model in the companion layout [[0, I], [-K/M, -C/M]] is badly
// scaled (‖K/M‖ = ω²): for the undamped oscillator at 50 Hz and T = 1 ms, ‖MT‖ ≈ 99, which
// costs four squarings and loses about 60 ε in the cos ωT entry; after balancing ‖MT‖ ≈ 0.3
// and the entries are correct to a few ε. Rows or columns that are zero off the diagonal (the
// hold rows of the augmented matrix) are left unscaled.
//
// Accuracy limit. Scaling and squaring evaluates the Padé approximant at 2^-s B, s = ⌈log2(‖B‖₁ /
// θ₁₃)⌉ (θ₁₃ = 5.37), and squares the result s times; each squaring can double the relative
// error of the entries that do not decay, so the result is accurate to about 2^s·u ≈ ‖B‖₁·u
// (u = 2^-53). This is also the conditioning of the problem itself: the relative condition
// number of e^B is at least ‖B‖ (Van Loan, SIAM J. Numer. Anal. 14(6), 1977), with equality
// for normal B. Higham 2005 (§2–3) analyses the squaring phase; A. H. Al-Mohy and N. J. Higham,
// "A new scaling and squaring algorithm for the matrix exponential", SIAM J. Matrix Anal. Appl.
// 31(3), 2009, show how the error grows with the number of squarings ("overscaling"). rtmor
// refuses ‖B‖₁ > kMaxExponentialNorm = 2^29, where that estimate reaches 2^-24, the unit
// roundoff of float, the coarsest arithmetic of the generated code: past it the discrete
// coefficients would be less accurate than the rounding the precision analysis accounts for.
// The shipped models at their rig steps are nine decades below it (the 152-state multibody
// washer at 5 kHz: ‖M‖₁ = 1.4·10³, 0.68 after balancing, measured with Octave's balance);
// reaching it takes poles above 5·10⁸/T rad/s, i.e. wrong units or a corrupted matrix.
#pragma once

#include <string>

#include "model/state_space.hpp"

namespace rtmor {

inline constexpr double kMaxExponentialNorm = 0x1p29;

// What the exponential is for, for the messages of balanced_exponential: "zoh", "[A B; 0 0]·T",
// the step, and n (the top-left n x n block of M is A·T, the rest of its first n rows the input
// part).
struct ExponentialUse {
  std::string method;
  std::string matrix;
  double sample_time = 0.0;
  Index states = 0;
};

// e^M. Throws NumericalError, naming `use`, the norm, the step and a step that would do:
//   - before computing, when ‖D⁻¹ M D‖₁ > kMaxExponentialNorm (accuracy limit above);
//   - after, when an entry of e^M is not finite (an unstable model whose growth per step,
//     e^{Re λ T}, exceeds the double range).
Matrix balanced_exponential(const Matrix& M, const ExponentialUse& use);

}  // namespace rtmor
