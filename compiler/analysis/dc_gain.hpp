// Static (DC) gain of a model.
//
//   continuous:  G(0) = D - C A^{-1} B        exists when A is nonsingular (no pole at s = 0)
//   discrete:    G(1) = D + C (I - A)^{-1} B  exists when I - A is nonsingular (no pole at z = 1)
//
// Numerical aspects: the matrix is factored by LU with partial pivoting; it counts as singular
// when its reciprocal condition estimate is below n·ε·100, since then the gain is dominated by
// round-off (a rigid-body mode gives rcond of order ε). An upper Hessenberg matrix (a real Schur
// form: the stable part a reduction measures its DC error on) is factored in LAPACK's band
// storage with one subdiagonal, O(n²) instead of O(n³), by the same pivoting rule.
#pragma once

#include <optional>

#include "model/state_space.hpp"

namespace rtmor {

std::optional<Matrix> dc_gain(const StateSpace& model);

// The same from the sparse descriptor form, for models too large to densify: one sparse LU
// (UMFPACK) of A (continuous; E does not enter at s = 0) or of E - A (discrete). Only a
// structurally or exactly singular matrix is detected (no condition estimate): nullopt then.
std::optional<Matrix> dc_gain(const SparseStateSpace& model);

}  // namespace rtmor
