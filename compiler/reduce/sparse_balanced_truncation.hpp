// Balanced truncation of a large sparse descriptor model from low-rank Gramian factors.
//
// Purpose
//   For an asymptotically stable E x' = A x + B u, y = C x + D u (E nonsingular, sparse), find
//   a standard-form Gr = (Ar, Br, Cr, D) of order r, without any n x n dense matrix.
//
// Method (low-rank square root method; Penzl 2006, Benner, Li, Penzl 2008)
//   1. X ≈ Zc Zc^T and Y ≈ Zo Zo^T by low-rank ADI (reduce/low_rank_adi.hpp).
//   2. Zo^T E Zc = U Σ V^T (thin SVD, at most rank(Zo) x rank(Zc)); the Hankel singular values
//      are σ = diag(Σ), since X E^T Y E has the eigenvalues σ² (the Gramians of the standard
//      form are X and E^T Y E).
//   3. sr:   T_R = Zc V_r Σ_r^{-1/2}, T_L = Zo U_r Σ_r^{-1/2}; then T_L^T E T_R = I_r in exact
//            arithmetic and the reduced model is balanced.
//      bfsr: T_R = orth(Zc V_r), T_L = orth(Zo U_r) (balancing-free, Varga 1991).
//      In both cases the projected pencil is brought to standard form with Er = T_L^T E T_R:
//      Ar = Er^{-1} T_L^T A T_R, Br = Er^{-1} T_L^T B, Cr = C T_R (Petrov–Galerkin projection;
//      with sr, Er differs from I only by the ADI error).
//   The order comes from ReductionOptions as on the dense path; the error bound 2·Σ_{i>r} σ_i
//   sums the computed σ only (those below the ADI accuracy are not known).
//
// References
//   T. Penzl, "Algorithms for model reduction of large dynamical systems", Linear Algebra Appl.
//   415, 2006. P. Benner, J.-R. Li, T. Penzl, "Numerical solution of large-scale Lyapunov
//   equations, Riccati equations, and linear-quadratic optimal control problems", Numer. Linear
//   Algebra Appl. 15, 2008. A. Varga, "Balancing-free square-root algorithm for computing
//   singular perturbation approximations", Proc. 30th IEEE CDC, 1991.
//
// Numerical aspects
//   The leading σ are accurate to about the relative ADI residual; σ below roughly
//   residual_tolerance · σ_1 are not. The unstable/marginal split of the dense path does not
//   exist here: the pencil must be asymptotically stable, else ADI reports no convergence
//   (NumericalError). Singular perturbation (spa) is dense-only: InputError.
#pragma once

#include "reduce/balanced_truncation.hpp"
#include "reduce/low_rank_adi.hpp"

namespace rtmor {

struct SparseHankelResult {
  Vector hsv;                // descending, min(rank Zc, rank Zo) values
  LowRankGramians gramians;  // factors and ADI statistics
};

SparseHankelResult sparse_hankel_singular_values(const SparseStateSpace& model,
                                                 const LowRankAdiOptions& adi);

// `statistics`, when given, receives the ADI run (iterations, shifts, factor ranks).
ReductionResult reduce_balanced_sparse(const SparseStateSpace& model,
                                       const ReductionOptions& options,
                                       const LowRankAdiOptions& adi,
                                       LowRankGramians* statistics = nullptr);

}  // namespace rtmor
