#include "analysis/spectral_separation.hpp"

#include <lapacke.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "analysis/real_schur.hpp"
#include "analysis/small_sylvester.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

using schur_block::Small;

// The rows of T in one group, and for every row r of T how many of the group's rows come
// before r: with that count, the group's rows strictly between two blocks are one contiguous
// range of the group's compact numbering (the groups keep T's order).
struct GroupRows {
  std::vector<Index> rows;
  std::vector<Index> before;  // n + 1 entries

  GroupRows(const std::vector<DiagonalBlock>& blocks, const std::vector<bool>& member, Index n) {
    before.assign(static_cast<std::size_t>(n + 1), 0);
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      for (Index r = blocks[k].begin; r < blocks[k].begin + blocks[k].size; ++r) {
        if (member[k])
          rows.push_back(r);
      }
    }
    Index count = 0;
    std::size_t next = 0;
    for (Index r = 0; r <= n; ++r) {
      before[static_cast<std::size_t>(r)] = count;
      if (next < rows.size() && rows[next] == r) {
        ++count;
        ++next;
      }
    }
  }
  Index size() const { return static_cast<Index>(rows.size()); }
  Index at(Index row) const { return before[static_cast<std::size_t>(row)]; }
};

// The basis of group G's invariant subspace: X (other-group rows x G columns, compact) and
// H = T̂_GG, by the sweep of the header comment.
struct GroupBasis {
  Matrix X, H;
};

GroupBasis group_basis(const Matrix& T, const std::vector<DiagonalBlock>& blocks,
                       const std::vector<bool>& in_group, const GroupRows& G, const GroupRows& O) {
  const Matrix TGG = T(G.rows, G.rows), TGO = T(G.rows, O.rows);
  const Matrix TOG = T(O.rows, G.rows), TOO = T(O.rows, O.rows);
  // T̂_GG starts as T_GG (quasi-triangular: the groups hold whole blocks) and gathers the
  // couplings through the other group's rows.
  GroupBasis basis{Matrix::Zero(O.size(), G.size()), TGG};
  Matrix& X = basis.X;
  Matrix& H = basis.H;
  if (O.size() == 0)
    return basis;
  for (std::size_t jb = 0; jb < blocks.size(); ++jb) {
    if (!in_group[jb])
      continue;
    const DiagonalBlock& j = blocks[jb];
    const Index jc = G.at(j.begin), js = j.size, o_hi = O.at(j.begin);
    if (o_hi == 0)
      continue;  // no other-group row above block j: its column of W is e_j, of T̂ that of T
    const Small Tjj = TGG.block(jc, jc, js, js);
    const Small S = -Tjj.transpose();
    for (std::size_t ib = jb; ib-- > 0;) {
      const DiagonalBlock& i = blocks[ib];
      const Index is = i.size, end = i.begin + is;
      const Index o_lo = O.at(end), o_count = o_hi - o_lo;
      if (in_group[ib]) {
        if (o_count > 0) {
          const Index ic = G.at(i.begin);
          H.block(ic, jc, is, js).noalias() +=
              TGO.block(ic, o_lo, is, o_count) * X.block(o_lo, jc, o_count, js);
        }
        continue;
      }
      const Index ic = O.at(i.begin), g_lo = G.at(end), g_count = jc - g_lo;
      Small rhs = -TOG.block(ic, jc, is, js);
      if (g_count > 0)
        rhs.noalias() += X.block(ic, g_lo, is, g_count) * H.block(g_lo, jc, g_count, js);
      if (o_count > 0)
        rhs.noalias() -= TOO.block(ic, o_lo, is, o_count) * X.block(o_lo, jc, o_count, js);
      const Small Tii = TOO.block(ic, ic, is, is);
      X.block(ic, jc, is, js) = schur_block::solve_sylvester(Tii, S, rhs, /*discrete=*/false);
    }
  }
  if (!X.allFinite()) {
    throw NumericalError(
        "separating the stable from the marginal/unstable poles: a Sylvester equation between "
        "two diagonal blocks of the Schur form has no finite solution (the two groups share an "
        "eigenvalue)");
  }
  return basis;
}

}  // namespace

SpectralSeparation separate_spectrum(const Matrix& T, const std::vector<bool>& in_first) {
  const Index n = T.rows();
  const std::vector<DiagonalBlock> blocks = diagonal_blocks(T);
  if (blocks.size() != in_first.size()) {
    throw std::invalid_argument("separate_spectrum: one group flag per diagonal block of T");
  }
  std::vector<bool> in_second(in_first.size());
  for (std::size_t k = 0; k < in_first.size(); ++k)
    in_second[k] = !in_first[k];
  const GroupRows first(blocks, in_first, n), second(blocks, in_second, n);

  SpectralSeparation out;
  out.first_rows = first.rows;
  out.second_rows = second.rows;
  GroupBasis one = group_basis(T, blocks, in_first, first, second);
  GroupBasis two = group_basis(T, blocks, in_second, second, first);
  out.T1 = std::move(one.H);
  out.T2 = std::move(two.H);
  out.W = Matrix::Identity(n, n);
  out.W(second.rows, first.rows) = one.X;
  out.W(first.rows, second.rows) = two.X;
  out.coupling_norm = std::sqrt(one.X.squaredNorm() + two.X.squaredNorm());
  if (n > 0 && first.size() > 0 && second.size() > 0) {
    double rcond = 0.0;
    const lapack_int info =
        LAPACKE_dtrcon(LAPACK_COL_MAJOR, '1', 'U', 'U', static_cast<lapack_int>(n), out.W.data(),
                       static_cast<lapack_int>(n), &rcond);
    if (info != 0)
      throw NumericalError("invalid argument " + std::to_string(-info) + " to LAPACK dtrcon");
    out.condition = rcond > 0.0 ? 1.0 / rcond : std::numeric_limits<double>::infinity();
  }
  return out;
}

std::pair<Matrix, Matrix> SpectralSeparation::split_rows(const Matrix& M) const {
  const Matrix Y = M.cols() == 0 ? M : Matrix(W.triangularView<Eigen::UnitUpper>().solve(M));
  return {Y(first_rows, Eigen::all), Y(second_rows, Eigen::all)};
}

std::pair<Matrix, Matrix> SpectralSeparation::split_columns(const Matrix& M) const {
  const Matrix Y = M.rows() == 0 ? M : Matrix(M * W.triangularView<Eigen::UnitUpper>());
  return {Y(Eigen::all, first_rows), Y(Eigen::all, second_rows)};
}

}  // namespace rtmor
