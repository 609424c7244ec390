// Shift parameters for the low-rank ADI iteration (reduce/low_rank_adi.hpp).
//
// The ADI error after shifts p_1..p_k is governed by the rational function
//   s(λ) = Π_j |(λ − p_j) / (λ + conj(p_j))|
// over the spectrum Λ(A, E): good shifts make max_{λ ∈ Λ} s(λ) small. Both heuristics below
// approximate Λ by Ritz values and return shifts in the open left half-plane. A complex
// conjugate pair is listed once, as the member with positive imaginary part; the ADI uses both.
//
// References
//   T. Penzl, "A cyclic low-rank Smith method for large sparse Lyapunov equations", SIAM J. Sci.
//   Comput. 21(4), 2000 (heuristic shifts, Algorithm 5.1).
//   P. Kürschner, "Efficient low-rank solution of large-scale matrix equations", PhD thesis,
//   OVGU Magdeburg, 2016, Sec. 4.3 (projection shifts), as in M-M.E.S.S. (shifts.method =
//   'projection').
#pragma once

#include <vector>

#include "reduce/shifted_solver.hpp"

namespace rtmor {

struct PenzlShiftParameters {
  Index arnoldi_steps = 40;  // k+: Arnoldi steps with E^{-1} A (large-magnitude Ritz values)
  Index inverse_steps = 30;  // k-: Arnoldi steps with A^{-1} E (small-magnitude Ritz values)
  Index shift_count = 20;    // l0: shifts selected (a complex pair counts as two)
};

// Ritz values of the pencil: those of E^{-1}A from Arnoldi (large magnitude) and reciprocals of
// those of A^{-1}E (small magnitude), started at the all-ones vector, in the open left
// half-plane. Needs one LU of E (skipped for E = I) and the factorization of A (shift 0).
// Throws NumericalError when none is stable.
std::vector<Complex> pencil_ritz_values(ShiftedSolver& solver, const SparseMatrix& A,
                                        const SparseMatrix& E,
                                        const PenzlShiftParameters& parameters);

// Penzl's heuristic: Ritz values R of E^{-1}A and reciprocals of Ritz values of A^{-1}E, from
// Arnoldi started at the all-ones vector; those in the open left half-plane form the candidate
// set, and shifts are picked greedily from it to minimise max_{r ∈ R} s(r) (Penzl's lp_mnmx).
// Needs one LU of E (skipped for E = I) and the factorization of A (shift 0). Throws
// NumericalError when no stable Ritz value is found.
std::vector<Complex> penzl_shifts(ShiftedSolver& solver, const SparseMatrix& A,
                                  const SparseMatrix& E, const PenzlShiftParameters& parameters);

// The pencil projected onto span(columns): U an orthonormal basis of the numerically
// independent columns (from their Gram matrix), A = U^T A U, E = U^T E U, and E U kept for
// the residual predictions of reduce/residual_shifts.hpp. With `transposed`, the pencil
// (A^T, E^T) of the dual equation. Throws NumericalError when the columns are numerically 0.
struct ProjectedPencil {
  Matrix U;   // n x r
  Matrix EU;  // n x r
  Matrix A;   // r x r
  Matrix E;   // r x r
};
ProjectedPencil project_pencil(const ShiftedSolver& solver, const Matrix& columns,
                               bool transposed = false);

// The eigenvalues of a projected pencil as shifts: reflected into the open left half-plane,
// infinite and purely imaginary ones dropped, one member per conjugate pair. Throws
// NumericalError when none is left.
std::vector<Complex> pencil_eigenvalue_shifts(const ProjectedPencil& pencil);

// Projection shifts: the eigenvalues of the pencil projected onto span(columns),
// (U^T A U, U^T E U) with U an orthonormal basis of the (numerically independent) columns.
// Eigenvalues in the right half-plane are reflected into the left one (the projected pencil
// of a stable but non-normal pencil may have some); infinite and purely imaginary ones are
// dropped. `columns` are the newest ADI solution columns (or B for the first shifts).
// With `transposed`, the columns belong to the dual equation and the pencil is (A^T, E^T).
std::vector<Complex> projection_shifts(const ShiftedSolver& solver, const Matrix& columns,
                                       bool transposed = false);

// Penzl's greedy choice (lp_mnmx) of about `count` shifts (pairs count two) from stable
// `candidates`: first the one minimising max_{c} s(c), then repeatedly the candidate where the
// contraction of the shifts chosen so far is worst.
std::vector<Complex> select_shifts(const std::vector<Complex>& candidates, Index count);

// Wachspress's optimal real shifts for a real spectrum Λ(A, E) ⊂ [−b, −a], 0 < a <= b: the
// solution of the rational minimax (Zolotarev) problem min_p max_{λ ∈ [a, b]} s(−λ), in
// closed form p_j = −b·dn((2j−1)K/(2J) | k), j = 1..J, with the modulus k = sqrt(1 − (a/b)²)
// and K = K(k). The count J is the smallest whose contraction on [a, b] is <= `contraction`;
// about ln(4b/a)·ln(4/contraction)/π². For a symmetric definite pencil (A = A^T < 0,
// E = E^T > 0) these beat the heuristics: no shift is spent on a part of the spectrum twice.
//
// References
//   E. L. Wachspress, "Iterative solution of the Lyapunov matrix equation", Appl. Math. Lett.
//   1(1), 1988; "The ADI model problem", 1995. J.-R. Li, J. White, "Low rank solution of
//   Lyapunov equations", SIAM J. Matrix Anal. Appl. 24(1), 2002, Sec. 5.
//   M. Abramowitz, I. Stegun, Handbook of Mathematical Functions, 16.4 and 17.6 (AGM for dn, K).
std::vector<double> wachspress_shifts(double a, double b, double contraction);

// The J Wachspress shifts for [−b, −a] (the closed form above, for a given J).
std::vector<double> wachspress_shifts_of_count(double a, double b, Index count);

// max over `candidates` of s(λ) for the given shifts (pairs expanded): the ADI contraction
// estimate that Penzl's selection minimises; used by the tests as an independent check.
double adi_contraction(const std::vector<Complex>& shifts, const std::vector<Complex>& candidates);

}  // namespace rtmor
