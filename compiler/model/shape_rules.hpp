// The shape rules of a state-space model (docs/formats.md, "Shape rules"), on declared sizes alone.
//
// A is n x n with n >= 1, B is n x m, C is p x n, D is p x m: n comes from A, m from B (or D),
// p from C (or D), and the first matrix that does not fit is named with both shapes ("B is 3x1
// but A is 4x4"). validate (model/state_space.hpp) applies them to a model; a reader applies them
// to the sizes its files declare, before it builds anything of the model's size (matrices,
// default names), so that a few bytes claiming 10^8 states fail at once.
#pragma once

#include <string>

#include "model/state_space.hpp"

namespace rtmor {

// "3x1".
std::string shape_text(Index rows, Index cols);

// Throws InputError at `source` for the first rule the shapes break.
void validate_shapes(Index a_rows, Index a_cols, Index b_rows, Index b_cols, Index c_rows,
                     Index c_cols, Index d_rows, Index d_cols, const std::string& source);

}  // namespace rtmor
