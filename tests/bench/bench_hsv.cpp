// Benchmark driver for Hankel singular values (tests/bench/bt_vs_octave.sh runs it).
//
//   bench_hsv generate structure|chain N OUTDIR   writes a model folder (m = p = 3)
//   bench_hsv time MODELDIR REPS HSVFILE          median wall time of hankel_singular_values
//                                                 over REPS runs (loading excluded), HSVs to
//                                                 HSVFILE with 17 digits
//
// structure: N/2 degrees of freedom, K = Φ diag(ω²) Φᵀ with ω log-uniform in [1, 1000] rad/s,
// Rayleigh damping 0.02·I + 2e-5·K (ζ about 0.1 % to 1 %), random force and displacement maps.
// chain: N/2 unit masses in a grounded spring chain, springs 1e4 N/m, the same damping law.
#include <fmt/core.h>

#include <Eigen/QR>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "analysis/hankel_singular_values.hpp"
#include "analysis/poles.hpp"
#include "io/load_model.hpp"
#include "io/model_folder.hpp"
#include "support/allocator.hpp"

namespace {

using rtmor::Index;
using rtmor::Matrix;

rtmor::StateSpace second_order(const Matrix& K, const Matrix& F, const Matrix& Cq) {
  const Index k = K.rows();
  rtmor::StateSpace g;
  g.A = Matrix::Zero(2 * k, 2 * k);
  g.A.topRightCorner(k, k) = Matrix::Identity(k, k);
  g.A.bottomLeftCorner(k, k) = -K;
  g.A.bottomRightCorner(k, k) = -(0.02 * Matrix::Identity(k, k) + 2e-5 * K);
  g.B = Matrix::Zero(2 * k, F.cols());
  g.B.bottomRows(k) = F;
  g.C = Matrix::Zero(Cq.rows(), 2 * k);
  g.C.leftCols(k) = Cq;
  g.D = Matrix::Zero(Cq.rows(), F.cols());
  rtmor::fill_default_names(g);
  return g;
}

Matrix gaussian(Index rows, Index cols, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Matrix X(rows, cols);
  for (Index i = 0; i < X.size(); ++i)
    X(i) = normal(rng);
  return X;
}

rtmor::StateSpace generate(const std::string& kind, Index n) {
  const Index k = n / 2;
  std::mt19937 rng(static_cast<unsigned>(n));
  if (kind == "chain") {
    Matrix K = Matrix::Zero(k, k);
    for (Index i = 0; i < k; ++i) {
      K(i, i) = 2e4;
      if (i + 1 < k)
        K(i, i + 1) = K(i + 1, i) = -1e4;
    }
    K(k - 1, k - 1) = 1e4;
    Matrix F = Matrix::Zero(k, 3), Cq = Matrix::Zero(3, k);
    F(0, 0) = F(k / 2, 1) = F(k - 1, 2) = 1.0;
    Cq(0, k - 1) = Cq(1, k / 3) = Cq(2, 0) = 1.0;
    return second_order(K, F, Cq);
  }
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Eigen::VectorXd omega2(k);
  for (Index i = 0; i < k; ++i)
    omega2(i) = std::pow(std::pow(1000.0, uniform(rng)), 2.0);
  const Matrix Phi = Eigen::HouseholderQR<Matrix>(gaussian(k, k, rng)).householderQ();
  const Matrix K = Phi * omega2.asDiagonal() * Phi.transpose();
  return second_order(0.5 * (K + K.transpose()), gaussian(k, 3, rng), gaussian(3, k, rng));
}

}  // namespace

int main(int argc, char** argv) {
  rtmor::keep_freed_memory_for_reuse();
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 4 && args[0] == "generate") {
    rtmor::write_model_folder(generate(args[1], std::stol(args[2])), args[3]);
    return 0;
  }
  if (args.size() == 4 && args[0] == "time") {
    const rtmor::StateSpace g = rtmor::load_model(args[1]);
    const int reps = std::stoi(args[2]);
    std::vector<double> seconds;
    rtmor::HankelSingularValues h;
    for (int r = 0; r < reps; ++r) {
      const auto start = std::chrono::steady_clock::now();
      h = rtmor::hankel_singular_values(g, rtmor::kDefaultStabilityMargin);
      seconds.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(seconds.begin(), seconds.end());
    std::FILE* out = std::fopen(args[3].c_str(), "w");
    if (out == nullptr)
      return 2;
    for (Index i = 0; i < h.hsv.size(); ++i)
      fmt::print(out, "{:.17g}\n", h.hsv(i));
    std::fclose(out);
    fmt::print("{:.6f}\n", seconds[seconds.size() / 2]);
    return 0;
  }
  fmt::print(stderr,
             "usage: bench_hsv generate structure|chain N OUTDIR\n"
             "       bench_hsv time MODELDIR REPS HSVFILE\n");
  return 2;
}
