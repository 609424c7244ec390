// Generated large sparse test structures: a rectangular lattice of lumped masses joined by
// springs, as a damped structural (second-order) model or as a heat-type (first-order) model.
//
// Lattice: nx x ny nodes, node (i, j) has index i + nx·j. Springs of stiffness k join horizontal
// and vertical neighbours, and every node has a spring k0 to ground, so the stiffness matrix
// K = k·L + k0·I (L: graph Laplacian of the grid) has eigenvalues in [k0, k0 + 8k]. With k0 > 0
// it is positive definite; with k0 = 0 the lattice floats free: K·1 = 0, the translation is a
// rigid-body mode (a double pole at s = 0 in a Jordan block of size 2, since D·1 = β K·1 + α M·1
// vanishes only when α = 0; with α > 0 the poles are 0 and −α). Node masses grow linearly along x,
// m_i = m·(1 + g·i/(nx−1)), giving the diagonal mass matrix M (so E ≠ I whenever m ≠ 1 or g ≠ 0).
//
//   structural (n = 2·nx·ny):  E = [I 0; 0 M],  A = [0 I; −K −D],  x = (q, q'),
//                              D = α M + β K (Rayleigh damping: modal damping ratio
//                              ζ(ω) = α/(2ω) + βω/2 at natural frequency ω)
//   heat (n = nx·ny):          E = M,  A = −K   (a symmetric negative definite pencil)
//
// Free bodies and unstable poles, for the sparse path's marginal/unstable part (issue 19):
//   bodies = K cuts the lattice into K strips of about nx/K columns each, with no springs
//   across the cuts. With k0 = 0 (and k > 0) each strip floats free: K rigid-body modes, i.e.
//   K eigenvalues 0 of the heat pencil, and of the structural one K eigenvalues 0 (each with
//   its partner at −α) when α > 0, 2K (Jordan blocks) when α = 0.
//   negative_springs = N (needs k0 = 0, N <= K) adds a spring of stiffness −c to ground at the
//   middle node of each of the first N strips. On a free strip K_b = k·L_b >= 0 with kernel 1,
//   and 1ᵀ(K_b − c e eᵀ)1 = −c < 0, so the rank-one change turns the zero eigenvalue into
//   exactly one negative one: exactly N unstable poles (heat, λ ≈ c/M_b with M_b the strip's
//   mass; structural with α > 0, s ≈ c/(α M_b): with M, D = αM + βK_springs positive definite
//   the right half-plane holds as many eigenvalues as K has negative ones, the inertia theorem
//   of Bilharz / Lancaster–Tismenetsky), and K − N rigid-body modes. The damping D is built
//   from the positive springs only.
//
// Inputs: force (structural) or heat flux (heat) at `inputs` nodes spread evenly over the node
// indices; outputs: displacement (temperature) at `outputs` nodes, spread with a half offset.
// With the defaults the natural frequencies lie in [10, 283] rad/s and ζ in [4.5 %, 14 %]
// (smallest at ω = sqrt(α/β)); smaller α, β give the lightly damped case ADI finds hard.
// The pencils are asymptotically stable for k0 > 0 and α, β >= 0 not both zero (structural) and
// for k0 > 0 (heat).
#pragma once

#include "model/state_space.hpp"

namespace rtmor {

enum class LatticeKind { kStructural, kHeat };

struct LatticeParameters {
  LatticeKind kind = LatticeKind::kStructural;
  Index nx = 10, ny = 10;           // nodes per row and per column
  double mass = 1.0;                // m: node mass (kg) or heat capacity
  double mass_gradient = 0.5;       // g: mass grows by this fraction from x = 0 to x = nx − 1
  double stiffness = 1.0e4;         // k: neighbour springs (N/m) or conductances
  double ground_stiffness = 1.0e2;  // k0: spring to ground at every node (0: free-floating)
  double alpha = 2.0;               // Rayleigh damping, mass part (1/s)
  double beta = 1.0e-3;             // Rayleigh damping, stiffness part (s)
  Index inputs = 1, outputs = 1;
  Index bodies = 1;                 // K: strips not joined to each other (see above)
  Index negative_springs = 0;       // N: springs of stiffness −c to ground, one per strip
  double negative_stiffness = 1.0;  // c > 0
};

// The lattice's second-order matrices (all nx·ny square or tall) and its input/output nodes;
// K includes the negative springs, D = αM + βK does not.
struct LatticeMatrices {
  SparseMatrix K, M, D;
  Matrix input_map;   // nx·ny x inputs:  F = input_map · u
  Matrix output_map;  // outputs x nx·ny: y = output_map · q
};

LatticeMatrices lattice_matrices(const LatticeParameters& parameters);

// The descriptor model of the lattice (see the header comment); throws InputError on
// parameters that make no model (non-positive sizes or masses, negative stiffness or damping).
SparseStateSpace lattice_model(const LatticeParameters& parameters);

}  // namespace rtmor
