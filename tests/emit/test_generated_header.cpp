// Every generated header is compiled with the contract's flags, run, and compared with the
// reference recursion; step() must not allocate.
#include <doctest/doctest.h>

#include <fstream>

#include "emit/generated_code.hpp"
#include "io/model_folder.hpp"
#include "pipeline/compile.hpp"
#include "realize/simulate.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using namespace rtmor;

namespace {

const std::string kShippedModel = std::string(RTMOR_SOURCE_DIR) + "/models/two_mass_chain";

struct Compiled {
  CompileSpec spec;
  CompileOutput output;
  std::string header;  // file name
};

// Writes a spec for the shipped model with the given discretize and emit settings into `dir`,
// runs `rtmor compile` on it (the CLI writes the header) and the pipeline in process (for the
// reference).
Compiled compile_spec(const test::TempDir& dir, const std::string& discretize,
                      const std::string& emit, const std::string& extra = "",
                      const std::string& model_path = kShippedModel) {
  std::ofstream(dir / "spec.yaml") << "model: " << model_path << "\n"
                                   << "discretize: " << discretize << "\n"
                                   << "emit: " << emit << "\n"
                                   << extra;
  const auto cli = test::run_rtmor("compile '" + (dir / "spec.yaml").string() + "' -o '" +
                                   dir.path().string() + "'");
  REQUIRE_MESSAGE(cli.exit_code == 0, cli.err);
  Compiled c;
  c.spec = load_compile_spec(dir / "spec.yaml");
  c.output = compile_model(c.spec);
  REQUIRE(c.output.files.size() == 1);
  c.header = c.output.files.begin()->first;
  CHECK(test::slurp(dir / c.header) == c.output.files.begin()->second);
  return c;
}

void check_against_reference(const std::string& discretize, const std::string& emit,
                             const std::string& qualified, const std::string& extra = "",
                             const std::string& model_path = kShippedModel) {
  test::TempDir dir;
  const Compiled c = compile_spec(dir, discretize, emit, extra, model_path);
  const StateSpace& model = c.output.realization.model;
  const StateUpdate update = state_update_of(c.output.realization);
  const PrecisionReport& report = c.output.precision;
  const Matrix step = step_input(model.inputs(), report.steps);
  const Matrix chirp = chirp_input(model.inputs(), report.steps, model.sample_time,
                                   report.chirp_f0_hz, report.chirp_f1_hz);
  for (const Matrix* inputs : {&step, &chirp}) {
    const test::GeneratedRun run = test::build_and_run(dir.path(), c.header, qualified, *inputs);
    REQUIRE_MESSAGE(run.built, run.build_log);
    CHECK(run.probe_allocations >= 2);  // the counting allocator sees allocations
    CHECK(run.step_allocations == 0);
    REQUIRE(run.outputs.cols() == inputs->cols());
    REQUIRE(run.outputs.rows() == model.outputs());
    const Matrix exact = simulate<long double>(model, *inputs);
    const double printed = inputs == &step ? report.step_deviation : report.chirp_deviation;
#if defined(__x86_64__) && !defined(__FMA__)
    // Baseline x86-64 (the contract's flags set no -march) has no FMA instruction to contract
    // a·b + c into, so the same operations in the same order must give the same bits: the
    // header and realize/simulate agree operation for operation.
    const Matrix same_order = c.spec.scalar == ScalarType::kDouble
                                  ? simulate<double>(model, *inputs, update)
                                  : simulate<float>(model, *inputs, update);
    CHECK((run.outputs.array() == same_order.array()).all());
#endif
    if (c.spec.scalar == ScalarType::kDouble) {
      // Same operations in the same order as simulate<double>: equal to round-off (an FMA
      // contraction by the compiler may change the last bits).
      CHECK(relative_deviation(run.outputs, simulate<double>(model, *inputs, update)) <= 1e-13);
      CHECK(relative_deviation(run.outputs, exact) <= 1e-12);
    } else {
      CHECK(relative_deviation(run.outputs, simulate<float>(model, *inputs, update)) <= 1e-5);
      // Within the bound printed in the header; 1 % slack for contracted FMAs on targets
      // that have them (none on baseline x86-64, where the two are identical).
      CHECK(relative_deviation(run.outputs, exact) <= 1.01 * printed + 1e-7);
    }
  }
}

// The header in `dir` compiles warning-free under clang-14 with the contract's flags (the
// callers skip this when clang is not installed).
void check_clang_accepts(const test::TempDir& dir, const std::string& header) {
  std::ofstream(dir / "use.cpp") << "#include \"" << header << "\"\n";
  const auto clang = test::run_command(
      "clang++-14 -std=c++17 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wsign-conversion "
      "-Werror -fno-exceptions -fno-rtti -fsyntax-only '" +
      (dir / "use.cpp").string() + "'");
  CHECK_MESSAGE(clang.exit_code == 0, clang.err);
}

}  // namespace

TEST_CASE("generated modal float header builds with the contract flags and matches the bound") {
  check_against_reference(
      "{sample_time: 1.0e-4, method: zoh}",
      "{name: ChainF, namespace: rig::chain, scalar: float, realization: modal}",
      "rig::chain::ChainF");
}

TEST_CASE("generated dense double header matches the double recursion to round-off") {
  check_against_reference("{sample_time: 5.0e-4, method: tustin}",
                          "{name: ChainD, scalar: double, realization: dense}", "ChainD");
}

TEST_CASE("generated dense header of 3 states (GCC's row-block remainder) matches, clang too") {
  // Up to 16 states the dense A x loop has a GCC form (rows in blocks of four) and a clang form
  // (emit/cpp_header.cpp); 3 states exercise the rows left over after the blocks.
  check_against_reference("{sample_time: 5.0e-4, method: zoh}",
                          "{name: Chain3, scalar: double, realization: dense}", "Chain3",
                          "reduce: {method: bfsr, order: 3}\n");
  // The clang branch builds warning-free with the contract flags, when clang is installed
  // (scripts/install-deps installs clang-14 for the fuzz targets).
  if (test::run_command("command -v clang++-14").exit_code != 0)
    return;
  test::TempDir dir;
  const Compiled c = compile_spec(dir, "{sample_time: 5.0e-4, method: zoh}",
                                  "{name: Chain4, scalar: float, realization: dense}");
  check_clang_accepts(dir, c.header);
}

TEST_CASE("generated headers with several inputs and real poles (modal, dense) match, clang too") {
  // Three lightly damped modes and a first-order lag: the modal update's pair loop and its
  // real-pole loop, both with the sum over several inputs (the shipped chain has one input and
  // no real pole), and 7 states, so that output() has a remainder after its blocks of four.
  // The double header is discretized by foh, which gives a D term.
  test::TempDir model_dir;
  Matrix A = Matrix::Zero(7, 7);
  const double omega[3] = {6.0, 40.0, 250.0};
  for (Index k = 0; k < 3; ++k)
    A.block(2 * k, 2 * k, 2, 2) << 0.0, 1.0, -omega[k] * omega[k], -0.04 * omega[k];
  A(6, 6) = -30.0;
  Matrix B(7, 3), C(2, 7);
  B << 0.0, 0.0, 0.0, 1.0, -0.5, 0.25, 0.0, 0.0, 0.0, 0.3, 2.0, -1.0, 0.0, 0.0, 0.0, -0.7, 0.1, 1.5,
      20.0, 5.0, -10.0;
  C << 1.0, 0.0, 0.5, 0.0, -0.2, 0.0, 0.1, 0.0, 0.1, 0.0, 1.0, 0.0, 0.3, -0.05;
  StateSpace g;
  g.A = A;
  g.B = B;
  g.C = C;
  g.D = Matrix::Zero(2, 3);
  g.input_names = {"u1", "u2", "u3"};
  g.output_names = {"y1", "y2"};
  g.state_names = {"x1", "x2", "x3", "x4", "x5", "x6", "lag"};
  write_model_folder(g, model_dir.path() / "three_inputs");
  const std::string folder = (model_dir.path() / "three_inputs").string();
  check_against_reference("{sample_time: 2.0e-4, method: zoh}",
                          "{name: Modal3In, scalar: float, realization: modal}", "Modal3In", "",
                          folder);
  check_against_reference("{sample_time: 2.0e-4, method: foh}",
                          "{name: Modal3InD, scalar: double, realization: modal}", "Modal3InD", "",
                          folder);
  // The dense form of the same model: up to 16 states its B u loop has a GCC form (states
  // outer) and a clang form (inputs outer), which differ only with more than one input.
  check_against_reference("{sample_time: 2.0e-4, method: zoh}",
                          "{name: Dense3In, scalar: float, realization: dense}", "Dense3In", "",
                          folder);
  test::TempDir dir;
  const Compiled c =
      compile_spec(dir, "{sample_time: 2.0e-4, method: foh}",
                   "{name: Modal3In, scalar: float, realization: modal}", "", folder);
  const std::string& h = c.output.files.begin()->second;
  REQUIRE(c.output.realization.complex_pairs == 3);
  for (const char* needle :
       {"static constexpr int kPairs = 3;", "static constexpr Scalar kLambda[1]",
        "for (int j = 1; j < kInputs; ++j) b += kB[j * kStates + s] * v[j];",
        "part[j - 4][i] += kC[j * kOutputs + i] * x_[j];", "kD[j * kOutputs + i] * u[j]"}) {
    CHECK_MESSAGE(h.find(needle) != std::string::npos, needle);
  }
  // Real poles only (an overdamped pair and a lag): no pair loop, no kSigma or kOmega.
  test::TempDir lag_dir;
  StateSpace lags;
  lags.A = Matrix::Zero(3, 3);
  lags.A << 0.0, 1.0, 0.0, -200.0, -60.0, 0.0, 0.0, 0.0, -5.0;
  lags.B = Matrix(3, 2);
  lags.B << 0.0, 0.0, 1.0, -0.5, 2.0, 1.0;
  lags.C = Matrix(1, 3);
  lags.C << 1.0, 0.2, -0.3;
  lags.D = Matrix::Zero(1, 2);
  lags.input_names = {"a", "b"};
  lags.output_names = {"y"};
  lags.state_names = {"p", "v", "lag"};
  write_model_folder(lags, lag_dir.path() / "lags");
  const std::string lag_folder = (lag_dir.path() / "lags").string();
  check_against_reference("{sample_time: 1.0e-3, method: zoh}",
                          "{name: Lags, scalar: float, realization: modal}", "Lags", "",
                          lag_folder);
  {
    test::TempDir lag_out;
    const Compiled lag =
        compile_spec(lag_out, "{sample_time: 1.0e-3, method: zoh}",
                     "{name: Lags, scalar: float, realization: modal}", "", lag_folder);
    const std::string& text = lag.output.files.begin()->second;
    CHECK(lag.output.realization.complex_pairs == 0);
    CHECK(text.find("static constexpr int kPairs = 0;") != std::string::npos);
    CHECK(text.find("static constexpr Scalar kLambda[3]") != std::string::npos);
    CHECK(text.find("kSigma") == std::string::npos);
  }
  // Warning-free under clang too, with the contract flags, when clang is installed
  // (scripts/install-deps installs clang-14 for the fuzz targets).
  if (test::run_command("command -v clang++-14").exit_code != 0)
    return;
  check_clang_accepts(dir, c.header);
}

TEST_CASE("generated schur header with a D term (foh) matches the reference") {
  check_against_reference("{sample_time: 2.0e-4, method: foh}",
                          "{name: ChainS, namespace: a::b::c, scalar: double, realization: schur}",
                          "a::b::c::ChainS");
}

TEST_CASE("generated header carries the contract and the provenance") {
  test::TempDir dir;
  const Compiled c =
      compile_spec(dir, "{sample_time: 1.0e-4, method: prewarp, prewarp_hz: 3.1}",
                   "{name: Chain, namespace: rig, scalar: float, realization: modal}");
  const std::string& h = c.output.files.begin()->second;
  for (const char* needle :
       {"static constexpr int kStates = 4;", "static constexpr int kInputs = 1;",
        "static constexpr int kOutputs = 2;", "static constexpr double kSamplePeriod = 0.0001;",
        "using Scalar = float;", "kInputNames[kInputs] = {\"force\"};",
        "kOutputNames[kOutputs] = {\"x1\", \"x2\"};", "void reset() noexcept",
        "void output(const Scalar* u, Scalar* y) const noexcept",
        "void update(const Scalar* u) noexcept", "void step(const Scalar* u, Scalar* y) noexcept",
        "namespace rig {", "generated by rtmor " RTMOR_VERSION, "Source: two_mass_chain (sha256 ",
        "discretize.method: prewarp", "discretize.prewarp_hz: 3.1", "emit.scalar: float",
        "precision analysis for scalar float", "verdict: safe"}) {
    CHECK_MESSAGE(h.find(needle) != std::string::npos, needle);
  }
  CHECK(h.find(c.output.realization.model.provenance.sha256) != std::string::npos);
  // No absolute path, no heap, no exceptions, no virtual, no I/O.
  for (const char* banned :
       {RTMOR_SOURCE_DIR, "new ", "malloc", "throw", "virtual", "printf", "#include"}) {
    CHECK_MESSAGE(h.find(banned) == std::string::npos, banned);
  }
  // The modal form (two pairs) in the split layout: no kA, σ - 1 and ω of the two pairs, no
  // real poles; the in-place pair update multiplies no zeros (4 products of states per pair).
  CHECK(h.find("kA[") == std::string::npos);
  CHECK(h.find("static constexpr int kPairs = 2;") != std::string::npos);
  CHECK(h.find("static constexpr Scalar kSigma[2]") != std::string::npos);
  CHECK(h.find("static constexpr Scalar kOmega[2]") != std::string::npos);
  CHECK(h.find("kLambda") == std::string::npos);
  std::size_t products = 0;
  for (const char* update : {"      x_[t] = ", "      x_[kPairs + t] = "}) {
    const std::size_t at = h.find(update);
    REQUIRE(at != std::string::npos);
    const std::string line = h.substr(at, h.find('\n', at) - at);
    products += static_cast<std::size_t>(std::count(line.begin(), line.end(), '*'));
  }
  CHECK(products == 4);
}
