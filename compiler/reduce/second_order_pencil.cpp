#include "reduce/second_order_pencil.hpp"

#include <vector>

namespace rtmor {

namespace {

using Triplets = std::vector<Eigen::Triplet<double, int>>;

SparseMatrix from_triplets(Index n, const Triplets& entries) {
  SparseMatrix m(n, n);
  m.setFromTriplets(entries.begin(), entries.end());
  m.makeCompressed();
  return m;
}

}  // namespace

std::optional<SecondOrderBlocks> second_order_blocks(const SparseMatrix& A, const SparseMatrix& E) {
  const Index n = A.rows();
  if (n < 2 || n % 2 != 0 || A.cols() != n)
    return std::nullopt;
  const Index N = n / 2;
  const bool identity_E = E.rows() == 0;
  if (!identity_E && (E.rows() != n || E.cols() != n))
    return std::nullopt;

  // A: (1,1) zero, (1,2) exactly the identity (each of its columns seen once).
  Triplets k, d, m;
  std::vector<bool> identity_seen(static_cast<std::size_t>(N), false);
  for (int c = 0; c < A.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(A, c); it; ++it) {
      if (it.value() == 0.0)
        continue;
      const Index i = it.row(), j = it.col();
      if (i < N) {
        if (j != i + N || it.value() != 1.0)
          return std::nullopt;
        identity_seen[static_cast<std::size_t>(i)] = true;
      } else if (j < N) {
        k.emplace_back(static_cast<int>(i - N), static_cast<int>(j), -it.value());
      } else {
        d.emplace_back(static_cast<int>(i - N), static_cast<int>(j - N), -it.value());
      }
    }
  }
  for (const bool seen : identity_seen)
    if (!seen)
      return std::nullopt;

  // E: the identity in the leading block, nothing off the diagonal blocks.
  if (identity_E) {
    for (Index i = 0; i < N; ++i)
      m.emplace_back(static_cast<int>(i), static_cast<int>(i), 1.0);
  } else {
    std::vector<bool> unit_seen(static_cast<std::size_t>(N), false);
    for (int c = 0; c < E.outerSize(); ++c) {
      for (SparseMatrix::InnerIterator it(E, c); it; ++it) {
        if (it.value() == 0.0)
          continue;
        const Index i = it.row(), j = it.col();
        if (i < N || j < N) {
          if (i != j || it.value() != 1.0)
            return std::nullopt;
          unit_seen[static_cast<std::size_t>(i)] = true;
        } else {
          m.emplace_back(static_cast<int>(i - N), static_cast<int>(j - N), it.value());
        }
      }
    }
    for (const bool seen : unit_seen)
      if (!seen)
        return std::nullopt;
  }
  return SecondOrderBlocks{from_triplets(N, k), from_triplets(N, d), from_triplets(N, m)};
}

}  // namespace rtmor
