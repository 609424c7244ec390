// A sparse descriptor model with a singular E of index 1 whose algebraic rows and columns of E
// are empty (the structure of a power-system or circuit export), built on a generated lattice:
//
//   E_l ẋ = A_l x + G w + B_l u        (the lattice, driven also by the algebraic variables)
//       0 = F x − 4 w + B_w u          (k algebraic equations, A_ww = −4 I: index 1)
//       y = C_l x + H w
//
// F reads the displacements of k nodes, G feeds w back as forces on k others, B_w and H give
// the inputs a direct path into w and the outputs a direct view of it, so the algebraic part
// has a feedthrough (D of the eliminated model is not zero). The algebraic states come last.
#pragma once

#include <vector>

#include "model/lattice_model.hpp"
#include "model/state_space.hpp"

namespace rtmor::test {

inline SparseStateSpace index_one_lattice(const LatticeParameters& lattice, Index algebraic) {
  const SparseStateSpace l = lattice_model(lattice);
  const Index nl = l.states(), k = algebraic, n = nl + k, nodes = nl / 2;
  const Index m = l.inputs(), p = l.outputs();
  std::vector<Eigen::Triplet<double, int>> a, e;
  for (Index j = 0; j < nl; ++j) {
    for (SparseMatrix::InnerIterator it(l.A, j); it; ++it)
      a.emplace_back(static_cast<int>(it.row()), static_cast<int>(j), it.value());
    for (SparseMatrix::InnerIterator it(l.E, j); it; ++it)
      e.emplace_back(static_cast<int>(it.row()), static_cast<int>(j), it.value());
  }
  for (Index i = 0; i < k; ++i) {
    const auto w = static_cast<int>(nl + i);
    const auto read = static_cast<int>((i * 7 + 1) % nodes);          // a displacement
    const auto push = static_cast<int>(nodes + (i * 5 + 3) % nodes);  // a velocity equation
    a.emplace_back(w, read, 0.5 + 0.1 * static_cast<double>(i));      // F
    a.emplace_back(w, w, -4.0);                                       // A_ww
    a.emplace_back(push, w, -20.0 - static_cast<double>(i));          // G
  }
  SparseStateSpace g;
  g.A.resize(n, n);
  g.A.setFromTriplets(a.begin(), a.end());
  g.E.resize(n, n);
  g.E.setFromTriplets(e.begin(), e.end());
  g.B = Matrix::Zero(n, m);
  g.B.topRows(nl) = l.B;
  g.C = Matrix::Zero(p, n);
  g.C.leftCols(nl) = l.C;
  for (Index i = 0; i < k; ++i) {
    g.B(nl + i, i % m) = 1.0 + 0.25 * static_cast<double>(i);
    g.C(i % p, nl + i) = 1e-3 * (1.0 + static_cast<double>(i));
  }
  g.D = Matrix::Zero(p, m);
  g.provenance.source_path = "index-one lattice";
  fill_default_names(g);
  return g;
}

}  // namespace rtmor::test
