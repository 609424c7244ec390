#include "model/lattice_model.hpp"

#include <fmt/core.h>

#include <cmath>
#include <vector>

#include "support/errors.hpp"

namespace rtmor {

namespace {

void check(bool ok, const std::string& message) {
  if (!ok)
    throw InputError({"lattice parameters"}, message);
}

// `count` node indices spread evenly over [0, nodes), offset by `offset` (fraction of a gap).
std::vector<Index> spread(Index nodes, Index count, double offset) {
  std::vector<Index> picked;
  for (Index j = 0; j < count; ++j) {
    const double position =
        (static_cast<double>(j) + offset) * static_cast<double>(nodes) / static_cast<double>(count);
    picked.push_back(std::min<Index>(nodes - 1, static_cast<Index>(position)));
  }
  return picked;
}

}  // namespace

LatticeMatrices lattice_matrices(const LatticeParameters& p) {
  check(p.nx >= 1 && p.ny >= 1, fmt::format("lattice size {} x {}: both must be >= 1", p.nx, p.ny));
  check(p.mass > 0.0 && p.mass_gradient > -1.0,
        "masses must be positive (mass > 0, gradient > -1)");
  check(p.stiffness >= 0.0 && p.ground_stiffness >= 0.0,
        "stiffness and ground stiffness must be >= 0");
  check(p.alpha >= 0.0 && p.beta >= 0.0, "Rayleigh damping alpha and beta must be >= 0");
  check(p.bodies >= 1 && p.bodies <= p.nx,
        fmt::format("bodies {}: must be between 1 and the {} columns (nx)", p.bodies, p.nx));
  check(p.negative_springs >= 0 && p.negative_springs <= p.bodies,
        fmt::format("negative springs {}: must be between 0 and the {} bodies", p.negative_springs,
                    p.bodies));
  if (p.negative_springs > 0) {
    check(p.ground_stiffness == 0.0 && p.stiffness > 0.0,
          "negative springs need free bodies (ground stiffness 0, stiffness > 0): only then is "
          "the number of unstable poles exactly the number of negative springs");
    check(p.negative_stiffness > 0.0 && std::isfinite(p.negative_stiffness),
          "the negative springs' stiffness c must be positive (the spring is -c)");
    check(p.kind == LatticeKind::kHeat || p.alpha > 0.0,
          "negative springs on a structural lattice need alpha > 0 (mass-proportional damping "
          "makes the number of unstable poles exactly the number of negative springs)");
  }
  const Index nodes = p.nx * p.ny;
  check(p.inputs >= 1 && p.inputs <= nodes && p.outputs >= 1 && p.outputs <= nodes,
        fmt::format("inputs and outputs must be between 1 and the {} nodes", nodes));

  const auto node = [&](Index i, Index j) { return static_cast<int>(i + p.nx * j); };
  const auto body = [&](Index i) { return i * p.bodies / p.nx; };  // strip of column i
  std::vector<Eigen::Triplet<double, int>> k_entries, m_entries;
  k_entries.reserve(static_cast<std::size_t>(5 * nodes));
  const auto spring = [&](int a, int b) {
    k_entries.emplace_back(a, a, p.stiffness);
    k_entries.emplace_back(b, b, p.stiffness);
    k_entries.emplace_back(a, b, -p.stiffness);
    k_entries.emplace_back(b, a, -p.stiffness);
  };
  for (Index j = 0; j < p.ny; ++j) {
    for (Index i = 0; i < p.nx; ++i) {
      const int a = node(i, j);
      k_entries.emplace_back(a, a, p.ground_stiffness);
      const double along = p.nx > 1 ? static_cast<double>(i) / static_cast<double>(p.nx - 1) : 0.0;
      m_entries.emplace_back(a, a, p.mass * (1.0 + p.mass_gradient * along));
      if (i + 1 < p.nx && body(i + 1) == body(i))
        spring(a, node(i + 1, j));
      if (j + 1 < p.ny)
        spring(a, node(i, j + 1));
    }
  }
  LatticeMatrices out;
  out.K.resize(nodes, nodes);
  out.K.setFromTriplets(k_entries.begin(), k_entries.end());
  out.M.resize(nodes, nodes);
  out.M.setFromTriplets(m_entries.begin(), m_entries.end());
  out.D = p.alpha * out.M + p.beta * out.K;
  // The negative springs, at the middle node of strips 0..N-1 (strip b: the columns i with
  // body(i) = b, i.e. from ceil(b·nx/K)).
  for (Index b = 0; b < p.negative_springs; ++b) {
    const Index first = (b * p.nx + p.bodies - 1) / p.bodies;
    const Index last = ((b + 1) * p.nx + p.bodies - 1) / p.bodies - 1;
    const int middle = node((first + last) / 2, p.ny / 2);
    out.K.coeffRef(middle, middle) -= p.negative_stiffness;
  }
  out.K.makeCompressed();
  out.input_map = Matrix::Zero(nodes, p.inputs);
  const std::vector<Index> in = spread(nodes, p.inputs, 0.25);
  for (Index j = 0; j < p.inputs; ++j)
    out.input_map(in[static_cast<std::size_t>(j)], j) = 1.0;
  out.output_map = Matrix::Zero(p.outputs, nodes);
  const std::vector<Index> outs = spread(nodes, p.outputs, 0.75);
  for (Index j = 0; j < p.outputs; ++j)
    out.output_map(j, outs[static_cast<std::size_t>(j)]) = 1.0;
  return out;
}

SparseStateSpace lattice_model(const LatticeParameters& p) {
  const LatticeMatrices lattice = lattice_matrices(p);
  const Index nodes = lattice.K.rows();
  SparseStateSpace model;
  if (p.kind == LatticeKind::kHeat) {
    model.E = lattice.M;
    model.A = -lattice.K;
    model.B = lattice.input_map;
    model.C = lattice.output_map;
  } else {
    const Index n = 2 * nodes;
    std::vector<Eigen::Triplet<double, int>> a_entries, e_entries;
    a_entries.reserve(
        static_cast<std::size_t>(nodes + lattice.K.nonZeros() + lattice.D.nonZeros()));
    for (Index i = 0; i < nodes; ++i) {
      const int row = static_cast<int>(i);
      const int col = static_cast<int>(nodes + i);
      a_entries.emplace_back(row, col, 1.0);  // q' = v
      e_entries.emplace_back(row, row, 1.0);
    }
    // Rows nodes.. of A: M v' = −K q − D v + F (K acts on q, D on v).
    const auto add_block = [&](const SparseMatrix& block, Index column_offset) {
      for (int c = 0; c < block.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(block, c); it; ++it)
          a_entries.emplace_back(static_cast<int>(nodes + it.row()),
                                 static_cast<int>(column_offset + it.col()), -it.value());
    };
    add_block(lattice.K, 0);
    add_block(lattice.D, nodes);
    for (int c = 0; c < lattice.M.outerSize(); ++c)
      for (SparseMatrix::InnerIterator it(lattice.M, c); it; ++it)
        e_entries.emplace_back(static_cast<int>(nodes + it.row()),
                               static_cast<int>(nodes + it.col()), it.value());
    model.A.resize(n, n);
    model.A.setFromTriplets(a_entries.begin(), a_entries.end());
    model.E.resize(n, n);
    model.E.setFromTriplets(e_entries.begin(), e_entries.end());
    model.B = Matrix::Zero(n, p.inputs);
    model.B.bottomRows(nodes) = lattice.input_map;
    model.C = Matrix::Zero(p.outputs, n);
    model.C.leftCols(nodes) = lattice.output_map;
  }
  model.A.makeCompressed();
  model.E.makeCompressed();
  model.D = Matrix::Zero(p.outputs, p.inputs);
  model.provenance.format = "generated lattice";
  fill_default_names(model);
  return model;
}

}  // namespace rtmor
