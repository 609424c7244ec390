// Free-floating structural lattices and their elastic part computed independently, for the
// tests of the stable/marginal separation and of balanced truncation on rigid-body modes.
//
// The model under test is the first-order form of model/lattice_model.hpp with k0 = 0. The
// reference is its elastic part built from the modes: K φ = ω² M φ (a symmetric-definite
// generalized eigenproblem, well conditioned even for repeated ω), φᵀ M φ = I. Rayleigh
// damping is diagonal in modal coordinates, so each elastic mode is the 2-state block
// [0 1; −ω² −(α + βω²)] with input φᵀ F and output C_q φ, and the rigid-body modes (ω = 0)
// are simply left out. That stable model needs no spectral separation at all, so its Hankel
// singular values are an independent reference for those of the stable part of the lattice.
#pragma once

#include <Eigen/Eigenvalues>
#include <vector>

#include "model/lattice_model.hpp"
#include "model/state_space.hpp"

namespace rtmor::test {

// The block-diagonal union of several lattices: one rigid-body mode per free lattice. Inputs
// and outputs are those of every part, stacked. Dense, standard form (E⁻¹ applied).
inline StateSpace lattice_union(const std::vector<LatticeParameters>& parts) {
  std::vector<StateSpace> models;
  Index n = 0, m = 0, p = 0;
  for (const LatticeParameters& q : parts) {
    models.push_back(to_dense(lattice_model(q)));
    n += models.back().states();
    m += models.back().inputs();
    p += models.back().outputs();
  }
  StateSpace g;
  g.A = Matrix::Zero(n, n);
  g.B = Matrix::Zero(n, m);
  g.C = Matrix::Zero(p, n);
  g.D = Matrix::Zero(p, m);
  Index i = 0, j = 0, k = 0;
  for (const StateSpace& s : models) {
    g.A.block(i, i, s.states(), s.states()) = s.A;
    g.B.block(i, j, s.states(), s.inputs()) = s.B;
    g.C.block(k, i, s.outputs(), s.states()) = s.C;
    i += s.states();
    j += s.inputs();
    k += s.outputs();
  }
  fill_default_names(g);
  return g;
}

// The elastic modes of the union above, as a stable modal model with the same inputs and
// outputs (see the header comment). Modes with ω² <= `rigid_floor`·max ω² are rigid.
inline StateSpace elastic_modal_model(const std::vector<LatticeParameters>& parts,
                                      double rigid_floor = 1e-10) {
  Index m = 0, p = 0;
  for (const LatticeParameters& q : parts) {
    m += q.inputs;
    p += q.outputs;
  }
  struct Mode {
    double omega2, damping;
    Vector b, c;  // full-width input row and output column
  };
  std::vector<Mode> modes;
  Index input_offset = 0, output_offset = 0;
  for (const LatticeParameters& q : parts) {
    const LatticeMatrices L = lattice_matrices(q);
    const Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> eig(Matrix(L.K), Matrix(L.M));
    const Vector omega2 = eig.eigenvalues();
    const Matrix& phi = eig.eigenvectors();  // φᵀ M φ = I
    for (Index k = 0; k < omega2.size(); ++k) {
      if (omega2(k) <= rigid_floor * omega2.maxCoeff())
        continue;
      Mode mode{omega2(k), q.alpha + q.beta * omega2(k), Vector::Zero(m), Vector::Zero(p)};
      mode.b.segment(input_offset, q.inputs) = L.input_map.transpose() * phi.col(k);
      mode.c.segment(output_offset, q.outputs) = L.output_map * phi.col(k);
      modes.push_back(mode);
    }
    input_offset += q.inputs;
    output_offset += q.outputs;
  }
  const Index n = 2 * static_cast<Index>(modes.size());
  StateSpace g;
  g.A = Matrix::Zero(n, n);
  g.B = Matrix::Zero(n, m);
  g.C = Matrix::Zero(p, n);
  g.D = Matrix::Zero(p, m);
  for (std::size_t k = 0; k < modes.size(); ++k) {
    const Index i = 2 * static_cast<Index>(k);
    g.A(i, i + 1) = 1.0;
    g.A(i + 1, i) = -modes[k].omega2;
    g.A(i + 1, i + 1) = -modes[k].damping;
    g.B.row(i + 1) = modes[k].b.transpose();
    g.C.col(i) = modes[k].c;
  }
  fill_default_names(g);
  return g;
}

// A free lattice: stiffness-proportional damping (α = 0, so the rigid-body mode is a Jordan
// block at s = 0), three inputs and outputs.
inline LatticeParameters free_lattice(Index nx, Index ny, double mass_gradient) {
  LatticeParameters q;
  q.nx = nx;
  q.ny = ny;
  q.mass_gradient = mass_gradient;
  q.ground_stiffness = 0.0;
  q.alpha = 0.0;
  q.beta = 1e-3;
  q.inputs = 3;
  q.outputs = 3;
  return q;
}

}  // namespace rtmor::test
