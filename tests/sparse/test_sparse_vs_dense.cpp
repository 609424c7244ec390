// The sparse low-rank balanced truncation against dense references on the same model:
// closed-form modal Gramians of generated lattices (tests/sparse/modal_reference.hpp) and,
// when ../shared/benchdata is present, SLICOT's HSVs of the steel profile rail_1357.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "io/model_folder.hpp"
#include "reduce/balanced_truncation.hpp"
#include "sparse/modal_reference.hpp"

namespace {

using namespace rtmor;

// The ADI settings of these comparisons: a residual of 1e-12.
LowRankAdiOptions tight_adi() {
  LowRankAdiOptions adi;
  adi.residual_tolerance = 1e-12;
  return adi;
}

// The leading HSVs on the sparse path.
HsvResult sparse_hsv(const SparseStateSpace& model, const LowRankAdiOptions& adi = tight_adi()) {
  ReductionOptions options;
  options.path = ReductionPath::kSparse;
  options.adi = adi;
  return balanced_hsv(model, options);
}

void check_leading_hsv(const Vector& sparse, const Vector& dense, Index count, double relative) {
  REQUIRE(sparse.size() >= count);
  for (Index i = 0; i < count; ++i) {
    CAPTURE(i);
    CHECK(std::abs(sparse(i) - dense(i)) <= relative * dense(i));
  }
}

// Reduced responses agree with each other (same order, same Gramians up to the ADI error) and
// with the full model within the balanced-truncation bound 2·Σ_{i>r} σ_i.
void check_reduced_responses(const LatticeParameters& p, const SparseStateSpace& model,
                             const test::ModalReference& ref, Index r,
                             const LowRankAdiOptions& adi = tight_adi()) {
  ReductionOptions options;
  options.method = TruncationMethod::kSquareRoot;
  options.order = r;
  options.path = ReductionPath::kSparse;
  options.adi = adi;
  const ReductionResult sparse = reduce_balanced(model, options);
  REQUIRE(sparse.order == r);
  const test::ModalReduced dense = test::modal_balanced_truncation(ref, r);
  const double bound = 2.0 * ref.hsv.tail(ref.hsv.size() - r).sum();
  CHECK(sparse.error_bound == doctest::Approx(bound).epsilon(1e-3));
  (void)p;
  for (double omega = 0.0; omega <= 400.0; omega += 7.3) {
    CAPTURE(omega);
    const Eigen::MatrixXcd g = ref.frequency_response(omega);
    const Eigen::MatrixXcd gs = test::frequency_response(sparse.reduced, omega);
    const Eigen::MatrixXcd gd = dense.frequency_response(omega);
    // The BT bound holds for exact Gramians; the ADI error (1e-12 relative) adds far less than
    // the 1 % slack.
    CHECK((g - gs).norm() <= 1.01 * bound);
    CHECK((g - gd).norm() <= 1.01 * bound);
    // Two truncations of one model from Gramians equal to ~1e-12: their difference is far below
    // the truncation error itself.
    CHECK((gs - gd).norm() <= 1e-3 * bound + 1e-10 * g.norm());
  }
}

}  // namespace

TEST_CASE("Sparse vs dense: heat lattice n = 900 (E != I), 10 leading HSVs to 1e-8") {
  LatticeParameters p;
  p.kind = LatticeKind::kHeat;
  p.nx = 36;
  p.ny = 25;
  p.inputs = 2;
  p.outputs = 2;
  const SparseStateSpace model = lattice_model(p);
  const test::ModalReference ref = test::modal_reference(p);
  const HsvResult sparse = sparse_hsv(model);
  check_leading_hsv(sparse.hsv, ref.hsv, 10, 1e-8);
  check_reduced_responses(p, model, ref, 12);
}

TEST_CASE("Sparse vs dense: damped mass-spring lattice n = 1000, 10 leading HSVs to 1e-8") {
  LatticeParameters p;
  p.nx = 25;
  p.ny = 20;
  const SparseStateSpace model = lattice_model(p);
  const test::ModalReference ref = test::modal_reference(p);
  const HsvResult sparse = sparse_hsv(model);
  check_leading_hsv(sparse.hsv, ref.hsv, 10, 1e-8);
  check_reduced_responses(p, model, ref, 16);
}

// Issue 19 item 2: light damping (ζ = α/(2ω) + βω/2 between 1.6 % at ω = 32 rad/s and 7 % at
// the top of the spectrum, against 4.5 %..14 % for the defaults) is where ADI needs many shifts:
// about 700 here at a residual of 1e-11 (1e-12 would take over 1000), hence the raised limit.
// The bound is checked at the same residual; its 1 % slack is still far above the ADI error.
TEST_CASE("Sparse vs dense: lightly damped lattice n = 1000, 10 leading HSVs to 1e-8") {
  LatticeParameters p;
  p.nx = 25;
  p.ny = 20;
  p.alpha = 0.5;
  p.beta = 5e-4;
  p.inputs = 2;
  p.outputs = 2;
  const SparseStateSpace model = lattice_model(p);
  const test::ModalReference ref = test::modal_reference(p);
  LowRankAdiOptions adi;
  adi.residual_tolerance = 1e-11;
  adi.max_iterations = 2000;
  const HsvResult sparse = sparse_hsv(model, adi);
  check_leading_hsv(sparse.hsv, ref.hsv, 10, 1e-8);
  check_reduced_responses(p, model, ref, 20, adi);
}

TEST_CASE("Sparse HSVs of rail_1357 match SLICOT AB13AD (when benchdata is present)") {
  // RTMOR_BENCHDATA, else ../shared/benchdata beside the repository (or beside a work-tree
  // folder holding it).
  const std::filesystem::path root(RTMOR_SOURCE_DIR);
  std::filesystem::path folder = root / "../shared/benchdata";
  if (!std::filesystem::exists(folder))
    folder = root / "../../shared/benchdata";
  if (const char* env = std::getenv("RTMOR_BENCHDATA"))
    folder = env;
  folder /= "rail_1357";
  if (!std::filesystem::exists(folder / "hsv_octave_control.txt")) {
    MESSAGE("skipped: no benchdata at " << folder.string());
    return;
  }
  const SparseStateSpace model = read_sparse_model_folder(folder);
  std::ifstream published(folder / "hsv_octave_control.txt");
  std::string line;
  std::vector<double> values;
  while (std::getline(published, line))
    if (!line.empty() && line[0] != '#')
      values.push_back(std::stod(line));
  REQUIRE(values.size() >= 10);
  const HsvResult sparse = sparse_hsv(model);
  check_leading_hsv(sparse.hsv, Eigen::Map<Vector>(values.data(), 10), 10, 1e-8);
}
