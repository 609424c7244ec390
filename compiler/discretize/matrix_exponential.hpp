// e^M for the augmented matrices of zoh and foh, computed on a balanced similarity.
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
#pragma once

#include "model/state_space.hpp"

namespace rtmor {

Matrix balanced_exponential(const Matrix& M);

}  // namespace rtmor
