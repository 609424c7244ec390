#include "analysis/additive_decomposition.hpp"

#include <fmt/format.h>

#include <cmath>
#include <complex>
#include <limits>
#include <utility>
#include <vector>

#include "analysis/poles.hpp"
#include "analysis/real_schur.hpp"
#include "analysis/spectral_separation.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

// The eigenvalue of a diagonal block (the one with Im >= 0 for a pair).
std::complex<double> block_eigenvalue(const Eigen::VectorXcd& eigenvalues, const DiagonalBlock& b) {
  const std::complex<double> first = eigenvalues(b.begin);
  return b.size == 2 && first.imag() < 0.0 ? eigenvalues(b.begin + 1) : first;
}

// The distance between two blocks' eigenvalue sets (a pair counts with its conjugate).
double block_distance(std::complex<double> a, std::complex<double> b) {
  return std::min(std::abs(a - b), std::abs(a - std::conj(b)));
}

// The stable block closest to a kept one and that distance; (blocks, infinity) when either set
// is empty.
std::pair<std::size_t, double> nearest_stable_block(const std::vector<std::complex<double>>& lambda,
                                                    const std::vector<bool>& stable) {
  std::pair<std::size_t, double> nearest{lambda.size(), std::numeric_limits<double>::infinity()};
  for (std::size_t j = 0; j < lambda.size(); ++j) {
    for (std::size_t i = 0; i < lambda.size() && stable[j]; ++i) {
      if (!stable[i] && block_distance(lambda[i], lambda[j]) < nearest.second)
        nearest = {j, block_distance(lambda[i], lambda[j])};
    }
  }
  return nearest;
}

}  // namespace

AdditiveDecomposition decompose_stable_unstable(const Matrix& A, const Matrix& B, const Matrix& C,
                                                const Matrix& D, bool discrete, double margin) {
  StabilityRegion region;
  region.margin = margin;
  return decompose_stable_unstable(A, B, C, D, discrete, region);
}

AdditiveDecomposition decompose_stable_unstable(const Matrix& A, const Matrix& B, const Matrix& C,
                                                const Matrix& D, bool discrete,
                                                const StabilityRegion& region) {
  const SystemSchur schur = real_schur_of_system(A, B, C);
  const std::vector<DiagonalBlock> blocks = diagonal_blocks(schur.T);
  std::vector<std::complex<double>> lambda(blocks.size());
  std::vector<bool> stable(blocks.size());
  const double radius = marginal_round_off_radius(A, discrete);
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    lambda[k] = block_eigenvalue(schur.eigenvalues, blocks[k]);
    stable[k] = classify_pole(lambda[k], discrete, region, radius) == PoleClass::kStable;
  }

  // Step 2 of the header: stable poles within δ of a kept one join it, until none is.
  AdditiveDecomposition out;
  const double norm1 = A.rows() > 0 ? A.cwiseAbs().colwise().sum().maxCoeff() : 0.0;
  const double delta = std::sqrt(std::numeric_limits<double>::epsilon()) * norm1;
  for (bool joined = true; joined;) {
    joined = false;
    for (std::size_t j = 0; j < blocks.size(); ++j) {
      if (!stable[j])
        continue;
      for (std::size_t i = 0; i < blocks.size(); ++i) {
        if (!stable[i] && block_distance(lambda[i], lambda[j]) <= delta) {
          stable[j] = false;
          out.kept_by_proximity += blocks[j].size;
          joined = true;
          break;
        }
      }
    }
  }
  // Step 3, with the fallback of the header: while the split is ill-conditioned, the stable
  // block nearest the kept set joins it (a cluster the δ rule missed, such as a Jordan chain at
  // the origin whose spread ε^{1/k}‖A‖ exceeds the round-off radius but not the cluster).
  SpectralSeparation split = separate_spectrum(schur.T, stable);
  for (int attempt = 0;
       !(split.condition <= kMaxSeparationCondition) && attempt < kMaxSeparationRetries;
       ++attempt) {
    const auto [nearest, distance] = nearest_stable_block(lambda, stable);
    if (nearest == blocks.size())
      break;
    stable[nearest] = false;
    out.kept_by_proximity += blocks[nearest].size;
    split = separate_spectrum(schur.T, stable);
  }
  out.separation_distance = nearest_stable_block(lambda, stable).second;
  if (!(split.condition <= kMaxSeparationCondition)) {
    throw NumericalError(fmt::format(
        "the stable part cannot be separated reliably from the {} marginal/unstable poles: the "
        "decoupling transformation has condition number {:.2e} (limit {:.0e}), the closest "
        "stable and kept poles are {:.3e} apart; {}",
        split.second_rows.size(), split.condition, kMaxSeparationCondition, out.separation_distance,
        region.boundary
            ? fmt::format("a --stability-boundary (now {:g}) further from those poles separates "
                          "them better",
                          *region.boundary)
            : fmt::format("a larger --stability-margin (now {:g}) keeps more poles exactly",
                          region.margin)));
  }
  out.D = D;
  out.As = split.T1;
  out.Au = split.T2;
  std::tie(out.Bs, out.Bu) = split.split_rows(schur.ZtB);
  std::tie(out.Cs, out.Cu) = split.split_columns(schur.CZ);
  out.coupling_norm = split.coupling_norm;
  out.separation_condition = split.condition;
  return out;
}

}  // namespace rtmor
