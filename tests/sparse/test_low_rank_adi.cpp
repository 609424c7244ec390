// Low-rank ADI (reduce/low_rank_adi.hpp) against the Lyapunov equations themselves: the true
// residual, formed densely on small generated lattices, must be below the tolerance and equal
// the residual factor product W W^T that the iteration uses for stopping.
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <utility>

#include "model/lattice_model.hpp"
#include "reduce/adi_shifts.hpp"
#include "reduce/low_rank_adi.hpp"
#include "reduce/residual_shifts.hpp"
#include "support/errors.hpp"

namespace {

using namespace rtmor;

double norm2(const Matrix& symmetric) {
  Eigen::SelfAdjointEigenSolver<Matrix> eig(symmetric, Eigen::EigenvaluesOnly);
  return eig.eigenvalues().cwiseAbs().maxCoeff();
}

// ||A X E^T + E X A^T + B B^T||_2 / ||B B^T||_2 with X = Z Z^T (or the transposed equation).
double true_residual(const SparseStateSpace& model, const Matrix& Z, const Matrix& B,
                     bool transposed) {
  Matrix a = Matrix(model.A), e = Matrix(model.E);
  if (transposed) {
    a.transposeInPlace();
    e.transposeInPlace();
  }
  const Matrix x = Z * Z.transpose();
  const Matrix r = a * x * e.transpose() + e * x * a.transpose() + B * B.transpose();
  return norm2(r) / norm2(B * B.transpose());
}

void check_factor(const SparseStateSpace& model, const LowRankFactor& f, const Matrix& B,
                  bool transposed, double tolerance) {
  const double residual = true_residual(model, f.Z, B, transposed);
  const Matrix w = f.residual_factor;
  const double factor_residual = norm2(w * w.transpose()) / norm2(B * B.transpose());
  CHECK(f.relative_residual <= tolerance);
  CHECK(factor_residual == doctest::Approx(f.relative_residual).epsilon(1e-6));
  // R = W W^T holds up to round-off in forming R (about eps·||A||·||X||·||E|| relative to
  // ||B B^T||); 10x the tolerance leaves room for that and for the column compression.
  CHECK(residual <= 10.0 * tolerance);
  CHECK(std::abs(residual - factor_residual) <= 5.0 * tolerance);
}

// Real shifts as the complex shifts adi_contraction takes, and a log-spaced real spectrum
// [-b, -a] to evaluate them on.
std::vector<Complex> as_complex(const std::vector<double>& shifts) {
  return {shifts.begin(), shifts.end()};
}

std::vector<Complex> log_spaced_spectrum(double a, double b) {
  std::vector<Complex> spectrum;
  for (int i = 0; i <= 4000; ++i)
    spectrum.emplace_back(-a * std::pow(b / a, i / 4000.0), 0.0);
  return spectrum;
}

}  // namespace

TEST_CASE("LR-ADI on a heat lattice (E != I, CHOLMOD): true residual below tolerance") {
  LatticeParameters p;
  p.kind = LatticeKind::kHeat;
  p.nx = 18;
  p.ny = 12;
  p.inputs = 2;
  p.outputs = 3;
  const SparseStateSpace model = lattice_model(p);
  REQUIRE_FALSE(model.has_identity_E());
  for (const AdiShiftStrategy strategy :
       {AdiShiftStrategy::kAuto, AdiShiftStrategy::kProjection, AdiShiftStrategy::kPenzl,
        AdiShiftStrategy::kWachspress, AdiShiftStrategy::kResidual}) {
    CAPTURE(to_string(strategy));
    LowRankAdiOptions options;
    options.residual_tolerance = 1e-10;
    options.shifts = strategy;
    const LowRankGramians g = low_rank_gramians(model, options);
    check_factor(model, g.controllability, model.B, false, options.residual_tolerance);
    check_factor(model, g.observability, model.C.transpose(), true, options.residual_tolerance);
    CHECK_FALSE(g.factorizations.starts_with("0 CHOLMOD"));  // the SPD path was taken
    for (const Complex s : g.shifts)
      CHECK(s.real() < 0.0);
  }
}

TEST_CASE("LR-ADI on a damped mass-spring lattice (complex shift pairs, UMFPACK)") {
  LatticeParameters p;
  p.nx = 12;
  p.ny = 8;  // n = 192
  const SparseStateSpace model = lattice_model(p);
  LowRankAdiOptions options;
  options.residual_tolerance = 1e-9;
  const LowRankGramians g = low_rank_gramians(model, options);
  check_factor(model, g.controllability, model.B, false, options.residual_tolerance);
  check_factor(model, g.observability, model.C.transpose(), true, options.residual_tolerance);
  bool complex_shift = false;
  for (const Complex s : g.shifts)
    complex_shift = complex_shift || s.imag() != 0.0;
  CHECK(complex_shift);
  // The pencil is not symmetric: the dual equation solves with the transposed factors, so every
  // complex shift is factored once, for both equations.
  Index complex_shifts = 0;
  for (const Complex s : g.shifts)
    complex_shifts += s.imag() != 0.0 ? 1 : 0;
  CHECK(g.factorizations.find(", " + std::to_string(complex_shifts) + " complex UMFPACK") !=
        std::string::npos);
}

TEST_CASE("LR-ADI on a damped mass-spring lattice: auto takes the projection shifts") {
  // The residual strategy is not taken: on this lattice it does not reach 1e-9 within 400
  // iterations where projection needs about 180 (docs/performance.md, issue 19 item 2).
  LatticeParameters p;
  p.nx = 12;
  p.ny = 8;  // n = 192
  const SparseStateSpace model = lattice_model(p);
  LowRankAdiOptions options;
  options.residual_tolerance = 1e-9;
  const LowRankGramians g = low_rank_gramians(model, options);
  CHECK(g.strategy == AdiShiftStrategy::kProjection);
  CHECK(g.controllability.iterations <= 200);
}

TEST_CASE("Residual shifts: the predicted contraction is the true one when U spans everything") {
  // With the newest columns spanning R^n the Galerkin step is the exact step, so the predicted
  // ||W_+(p)|| / ||W|| must equal the one of the real ADI step (formed densely here), for a real
  // shift and for a complex pair (there: per step, the square root of the pair's ratio).
  LatticeParameters p;
  p.nx = 4;
  p.ny = 3;  // n = 24
  const SparseStateSpace model = lattice_model(p);
  const Index n = model.states();
  ShiftedSolver solver(model.A, model.E, false);
  const Matrix W = model.C.transpose();
  const Matrix everything = Matrix::Identity(n, n);
  for (const bool transposed : {false, true}) {
    CAPTURE(transposed);
    const ProjectedResidual projected = project_residual(solver, W, everything, transposed);
    const Matrix e = transposed ? Matrix(Matrix(model.E).transpose()) : Matrix(model.E);
    for (const Complex shift : {Complex(-7.0, 0.0), Complex(-3.0, 40.0)}) {
      CAPTURE(shift);
      Matrix next;
      double steps = 1.0;
      if (shift.imag() == 0.0) {
        next = W - 2.0 * shift.real() * e * solver.solve(shift.real(), W, transposed);
      } else {
        const ComplexMatrix v = solver.solve(shift, W, transposed);
        const double delta = shift.real() / shift.imag();
        next = W - 4.0 * shift.real() * e * (v.real() + delta * v.imag());
        steps = 2.0;
      }
      const double ratio =
          std::pow(norm2(next.transpose() * next) / norm2(W.transpose() * W), 0.5 / steps);
      CHECK(predicted_contraction(projected, shift) == doctest::Approx(ratio).epsilon(1e-8));
    }
  }
}

TEST_CASE("LR-ADI with Wachspress shifts: one cycle, every shift factored once, real shifts") {
  // The heat lattice's pencil is symmetric definite, so `auto` takes Wachspress shifts; they are
  // computed for the whole spectral interval, so the residual reaches the tolerance within
  // (about) one cycle and every factorization serves both equations.
  LatticeParameters p;
  p.kind = LatticeKind::kHeat;
  p.nx = 30;
  p.ny = 20;
  p.inputs = 2;
  p.outputs = 2;
  const SparseStateSpace model = lattice_model(p);
  LowRankAdiOptions options;
  options.residual_tolerance = 1e-10;
  const LowRankGramians g = low_rank_gramians(model, options);
  for (const Complex s : g.shifts)
    CHECK(s.imag() == 0.0);
  const Index iterations = std::max(g.controllability.iterations, g.observability.iterations);
  CHECK(static_cast<Index>(g.shifts.size()) == iterations);
  // Factorizations: one per shift, plus shift 0 for the inverse Arnoldi of the Ritz values.
  CHECK(g.factorizations.starts_with(std::to_string(iterations + 1) + " CHOLMOD"));
  check_factor(model, g.controllability, model.B, false, options.residual_tolerance);
}

TEST_CASE("LR-ADI compresses Z in place when it outgrows its column budget") {
  LatticeParameters p;
  p.kind = LatticeKind::kHeat;
  p.nx = 18;
  p.ny = 12;
  p.inputs = 3;
  p.outputs = 2;
  const SparseStateSpace model = lattice_model(p);
  LowRankAdiOptions options;
  options.residual_tolerance = 1e-10;
  options.factor_column_budget = 24;  // ~8 steps of 3 columns: several compressions
  const LowRankGramians g = low_rank_gramians(model, options);
  LowRankAdiOptions unlimited = options;
  unlimited.factor_column_budget = 0;
  const LowRankGramians reference = low_rank_gramians(model, unlimited);
  // Compression happened (fewer columns than 3 per step) and Z Z^T is the same up to the
  // ADI residual: the same equations are solved to the same tolerance.
  CHECK(g.controllability.Z.cols() < 3 * g.controllability.iterations);
  check_factor(model, g.controllability, model.B, false, options.residual_tolerance);
  const Matrix x = g.controllability.Z * g.controllability.Z.transpose();
  const Matrix x_ref = reference.controllability.Z * reference.controllability.Z.transpose();
  CHECK((x - x_ref).norm() <= 1e-8 * x_ref.norm());
}

TEST_CASE("Wachspress shifts on a complex spectrum are refused with a clear message") {
  LatticeParameters p;
  p.nx = 10;
  p.ny = 6;
  const SparseStateSpace model = lattice_model(p);
  LowRankAdiOptions options;
  options.shifts = AdiShiftStrategy::kWachspress;
  try {
    (void)low_rank_gramians(model, options);
    FAIL("expected NumericalError");
  } catch (const NumericalError& e) {
    CHECK(std::string(e.what()).find("need a real spectrum") != std::string::npos);
  }
}

TEST_CASE("LR-ADI stops with NumericalError at the iteration limit, naming the residual") {
  LatticeParameters p;
  p.nx = 20;
  p.ny = 10;
  p.alpha = 0.01;  // ζ down to 0.2 %: ADI converges very slowly
  p.beta = 1e-6;
  const SparseStateSpace model = lattice_model(p);
  LowRankAdiOptions options;
  options.max_iterations = 30;
  try {
    (void)low_rank_gramians(model, options);
    FAIL("expected NumericalError");
  } catch (const NumericalError& e) {
    const std::string message = e.what();
    CHECK(message.find("did not converge") != std::string::npos);
    CHECK(message.find("after 30 iterations") != std::string::npos);
  }
}

TEST_CASE("Column compression keeps Z Z^T and drops dependent columns") {
  const Index n = 200;
  const Matrix basis = Matrix::Random(n, 5);
  const Matrix mix = Matrix::Random(5, 30);
  const Matrix z = basis * mix;  // rank 5 in 30 columns
  const Matrix compressed = compress_columns(z, 1e-12);
  CHECK(compressed.cols() == 5);
  const Matrix x = z * z.transpose();
  const Matrix xc = compressed * compressed.transpose();
  CHECK((x - xc).norm() <= 1e-12 * x.norm());
}

TEST_CASE("Penzl shift selection contracts every candidate and beats a single shift") {
  std::vector<Complex> candidates;
  for (int k = 0; k < 30; ++k)  // a spectrum on [-1e4, -1] with some complex pairs
    candidates.emplace_back(-std::pow(10.0, 4.0 * k / 29.0), k % 3 == 0 ? 5.0 * k : 0.0);
  const std::vector<Complex> chosen = select_shifts(candidates, 8);
  CHECK(chosen.size() >= 4);
  for (const Complex s : chosen)
    CHECK(s.real() < 0.0);
  // Every shift reduces the contraction bound: the 8 chosen ones beat the best single one.
  const double best_single = adi_contraction({chosen.front()}, candidates);
  CHECK(adi_contraction(chosen, candidates) < best_single);
  CHECK(adi_contraction(chosen, candidates) < 1.0);
}

TEST_CASE("Wachspress shifts: closed forms and the equioscillation of the minimax solution") {
  const double a = 1e-3, b = 10.0;
  // J = 1: the minimax shift of |(λ − p)/(λ + p)| over [a, b] is −sqrt(a b).
  const std::vector<double> one = wachspress_shifts_of_count(a, b, 1);
  REQUIRE(one.size() == 1);
  CHECK(one[0] == doctest::Approx(-std::sqrt(a * b)).epsilon(1e-12));
  // Any J: the shifts are symmetric about sqrt(a b) on a log scale, p_j p_{J+1-j} = a b
  // (dn(u) dn(K − u) = k'), and lie in [−b, −a].
  const Index J = 7;
  const std::vector<double> shifts = wachspress_shifts_of_count(a, b, J);
  REQUIRE(static_cast<Index>(shifts.size()) == J);
  for (Index j = 0; j < J; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    CHECK(shifts[jj] <= -a);
    CHECK(shifts[jj] >= -b);
    CHECK(shifts[jj] * shifts[static_cast<std::size_t>(J - 1 - j)] ==
          doctest::Approx(a * b).epsilon(1e-10));
  }
  // Minimax optimality shows as equioscillation: the error function reaches its maximum over
  // [a, b] at both ends, and at J − 1 interior points.
  const std::vector<Complex> spectrum = log_spaced_spectrum(a, b);
  const std::vector<Complex> chosen = as_complex(shifts);
  const double worst = adi_contraction(chosen, spectrum);
  CHECK(adi_contraction(chosen, {Complex(-a, 0.0)}) == doctest::Approx(worst).epsilon(1e-6));
  CHECK(adi_contraction(chosen, {Complex(-b, 0.0)}) == doctest::Approx(worst).epsilon(1e-6));
  // And it beats J log-spaced shifts, the usual hand-made choice.
  std::vector<Complex> log_spaced;
  for (Index j = 0; j < J; ++j)
    log_spaced.emplace_back(-a * std::pow(b / a, (static_cast<double>(j) + 0.5) / J), 0.0);
  CHECK(worst < adi_contraction(log_spaced, spectrum));
}

TEST_CASE("Wachspress shift count meets the contraction target, close to the asymptotic count") {
  const double a = 1.8e-5, b = 618.0;  // the spectral interval of the steel profile rail_79841
  const double target = 1e-5;
  const std::vector<double> shifts = wachspress_shifts(a, b, target);
  const std::vector<Complex> spectrum = log_spaced_spectrum(a, b);
  CHECK(adi_contraction(as_complex(shifts), spectrum) <= target * 1.001);
  // One shift fewer misses it: the count is the smallest.
  const std::vector<double> fewer =
      wachspress_shifts_of_count(a, b, static_cast<Index>(shifts.size()) - 1);
  CHECK(adi_contraction(as_complex(fewer), spectrum) > target);
  // Asymptotic count for k' = a/b -> 0: the error is about 4 exp(-π² J / (2 ln(4 b / a))).
  const double asymptotic = 2.0 * std::log(4.0 * b / a) * std::log(4.0 / target) / (M_PI * M_PI);
  CHECK(static_cast<double>(shifts.size()) == doctest::Approx(asymptotic).epsilon(0.1));
  CHECK_THROWS_AS(wachspress_shifts(0.0, 1.0, 1e-3), NumericalError);
}

namespace {

Vector hsv_of(const SparseStateSpace& model, const LowRankGramians& g) {
  const Matrix ez =
      model.E.rows() == 0 ? g.controllability.Z : Matrix(model.E * g.controllability.Z);
  Eigen::JacobiSVD<Matrix> svd(g.observability.Z.transpose() * ez);
  return svd.singularValues();
}

}  // namespace

TEST_CASE("LowRankAdi continued to a smaller tolerance: the HSVs of a run straight there") {
  // The continuation keeps Z, W, the histories and the shift source, so it costs only the
  // further steps (fewer than a rerun from the start) and its iterates up to the first tolerance
  // are those of the first run; its leading HSVs equal a cold run's at the smaller tolerance to
  // the 1e-6 the driver's accuracy check asks (reduce/hsv_accuracy.hpp).
  LatticeParameters heat;
  heat.kind = LatticeKind::kHeat;
  heat.nx = 18;
  heat.ny = 12;
  heat.inputs = 2;
  heat.outputs = 2;
  LatticeParameters structural;
  structural.nx = 12;
  structural.ny = 8;
  structural.inputs = 2;
  structural.outputs = 2;
  for (const LatticeParameters& p : {heat, structural}) {
    CAPTURE(p.kind == LatticeKind::kHeat);
    const SparseStateSpace model = lattice_model(p);
    LowRankAdiOptions options;
    options.residual_tolerance = 1e-7;
    LowRankAdi warm(model, options);
    warm.iterate_to(1e-7);
    const LowRankGramians first = warm.gramians();
    warm.iterate_to(1e-12);
    const LowRankGramians& continued = warm.gramians();
    LowRankAdiOptions tight = options;
    tight.residual_tolerance = 1e-12;
    const LowRankGramians cold = low_rank_gramians(model, tight);

    check_factor(model, continued.controllability, model.B, false, 1e-12);
    check_factor(model, continued.observability, model.C.transpose(), true, 1e-12);
    // A continuation: the first run's factor is a column prefix, its history a prefix.
    for (const auto& [a, b] : {std::pair{&first.controllability, &continued.controllability},
                               std::pair{&first.observability, &continued.observability}}) {
      REQUIRE(b->Z.cols() > a->Z.cols());
      CHECK(b->Z.leftCols(a->Z.cols()) == a->Z);
      REQUIRE(b->residual_history.size() > a->residual_history.size());
      CHECK(std::equal(a->residual_history.begin(), a->residual_history.end(),
                       b->residual_history.begin()));
    }
    // Cheaper than a rerun: the shifts of the first run are not repeated.
    CHECK(continued.shifts.size() < first.shifts.size() + cold.shifts.size());
    const Vector s_warm = hsv_of(model, continued), s_cold = hsv_of(model, cold);
    Index leading = 0;
    while (leading < s_cold.size() && s_cold(leading) >= 1e-3 * s_cold(0))
      ++leading;
    REQUIRE(leading >= 2);
    for (Index i = 0; i < leading; ++i)
      CHECK(s_warm(i) == doctest::Approx(s_cold(i)).epsilon(1e-6));
  }
}

TEST_CASE("LowRankAdi: a continuation that fails leaves the factors of the last tolerance") {
  LatticeParameters p;
  p.nx = 12;
  p.ny = 8;
  LowRankAdiOptions options;
  options.residual_tolerance = 1e-5;
  const SparseStateSpace model = lattice_model(p);
  LowRankAdi run(model, options);
  run.iterate_to(1e-5);
  const LowRankGramians before = run.gramians();
  CHECK_THROWS_AS(run.iterate_to(1e-30), NumericalError);
  const LowRankGramians& after = run.gramians();
  CHECK(after.controllability.Z == before.controllability.Z);
  CHECK(after.observability.Z == before.observability.Z);
  CHECK(after.controllability.residual_factor == before.controllability.residual_factor);
  CHECK(after.controllability.residual_history == before.controllability.residual_history);
  CHECK(after.shifts == before.shifts);
  // ... and it can be continued from there.
  run.iterate_to(1e-7);
  check_factor(model, run.gramians().controllability, model.B, false, 1e-7);
}
