// The list of a model's modes that the generated header carries as a comment
// (emit/cpp_header.hpp): what the reduction kept, in the terms a rig engineer checks it by.
//
// The modes are those of the reduced continuous model (its A, before discretization), one line
// each, by ascending natural frequency (analysis/modes.hpp): a complex pair λ, λ̄ as its natural
// frequency |λ| / 2π in Hz and damping ratio ζ = -Re λ / |λ|; a real pole as itself, s in 1/s,
// with its time constant -1/s; the poles at s = 0 (rigid-body modes and integrators, whose
// computed eigenvalues scatter within the round-off radius of analysis/poles.hpp) counted on
// one line. Marginal (undamped) and unstable modes are marked, by the classification of
// analysis/poles.hpp. A model that was given discrete has no continuous A; its poles z are then
// listed as s = ln(z) / T.
//
// Digits: six significant for frequencies and poles, four for damping ratios, so that the
// header's bytes do not depend on the last bits the eigensolver returns; the poles at s = 0 are
// counted without values, which are round-off.
#pragma once

#include <string>
#include <vector>

#include "model/state_space.hpp"

namespace rtmor {

// The comment lines (without "//"), a title line first. `sample_time` 0: A is continuous.
std::vector<std::string> kept_modes_lines(const Matrix& A, double sample_time);

}  // namespace rtmor
