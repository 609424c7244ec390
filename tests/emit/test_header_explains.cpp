// The generated header explains itself (issue 22, item 4): its units, its list of kept modes and
// the reduction's bound, and the state functions set_state(), reset(x0) and settle(u), each
// checked against something computed independently here (closed forms, Eigen on the models of
// the pipeline's stages) and by compiling and running the header.
#include <doctest/doctest.h>

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>

#include "emit/generated_code.hpp"
#include "pipeline/compile.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using namespace rtmor;

namespace {

const std::string kChain = std::string(RTMOR_SOURCE_DIR) + "/models/two_mass_chain";

struct Compiled {
  CompileOutput output;
  std::string header_name, header;
};

// `rtmor compile` of a spec with these lines into `dir` (the CLI writes the header), and the
// pipeline in process for the stages' models.
Compiled compile(const test::TempDir& dir, const std::string& spec_body) {
  std::ofstream(dir / "spec.yaml") << spec_body;
  const auto cli = test::run_rtmor("compile '" + (dir / "spec.yaml").string() + "' -o '" +
                                   dir.path().string() + "'");
  REQUIRE_MESSAGE(cli.exit_code == 0, cli.err);
  Compiled c;
  c.output = compile_model(load_compile_spec(dir / "spec.yaml"));
  c.header_name = c.output.files.begin()->first;
  c.header = test::slurp(dir / c.header_name);
  REQUIRE(c.header == c.output.files.begin()->second);
  return c;
}

std::string chain_spec(const std::string& emit, const std::string& extra = "") {
  return "model: " + kChain +
         "\ninputs: [force]\noutputs: [x1, x2]\n"
         "discretize: {sample_time: 1.0e-4, method: zoh}\nemit: " +
         emit + "\n" + extra;
}

// The header in `dir` driven by a program that (1) settles at u = (1.5, 2.5, ...) and steps
// 2000 times at that u, (2) from rest steps 50 times under a varying input, saves state(), steps
// 50 more, restores the saved state by set_state() and by reset(x0) and steps the same 50 again.
// Prints the outputs of (1) and of the three 50-step blocks, %.17g each.
std::vector<double> run_state_driver(const test::TempDir& dir, const std::string& header,
                                     const std::string& qualified) {
  std::ofstream(dir / "driver.cpp") << fmt::format(R"(#include <cmath>
#include <cstdio>

#include "{0}"

using Model = {1};
using Scalar = Model::Scalar;

static void input_at(int k, Scalar* u) {{
  for (int j = 0; j < Model::kInputs; ++j)
    u[j] = static_cast<Scalar>(std::sin(0.05 * k + j) + 0.3 * std::cos(0.21 * k));
}}

static void block(Model& model, int first) {{
  Scalar u[Model::kInputs], y[Model::kOutputs];
  for (int k = first; k < first + 50; ++k) {{
    input_at(k, u);
    model.step(u, y);
    for (int i = 0; i < Model::kOutputs; ++i) std::printf("%.17g\n", static_cast<double>(y[i]));
  }}
}}

int main() {{
  Model model;
  Scalar u[Model::kInputs], y[Model::kOutputs];
  for (int j = 0; j < Model::kInputs; ++j) u[j] = static_cast<Scalar>(1.5 + j);
  model.settle(u);
  for (int k = 0; k < 2000; ++k) {{
    model.step(u, y);
    for (int i = 0; i < Model::kOutputs; ++i) std::printf("%.17g\n", static_cast<double>(y[i]));
  }}
  model.reset();
  for (int k = 0; k < 50; ++k) {{
    input_at(k, u);
    model.step(u, y);
  }}
  Scalar saved[Model::kStates];
  for (int i = 0; i < Model::kStates; ++i) saved[i] = model.state()[i];
  block(model, 50);
  model.set_state(saved);
  block(model, 50);
  model.reset(saved);
  block(model, 50);
  return 0;
}}
)",
                                                   header, qualified);
  const auto build = test::build_driver(dir.path());
  REQUIRE_MESSAGE(build.exit_code == 0, (build.out + build.err));
  const auto run = test::run_command("cd '" + dir.path().string() + "' && ./driver");
  REQUIRE(run.exit_code == 0);
  std::istringstream in(run.out);
  std::vector<double> values;
  for (double v; in >> v;)
    values.push_back(v);
  return values;
}

// G(z = 1) = D + C (I − A)⁻¹ B of the discrete model, by Eigen's full-pivoting LU (the header's
// kSettle comes from partial pivoting on the realized model's coordinates).
Matrix discrete_dc_gain(const StateSpace& m) {
  const Matrix I = Matrix::Identity(m.states(), m.states());
  return m.D + m.C * Eigen::FullPivLU<Matrix>(I - m.A).solve(m.B);
}

void check_settle_and_state(const std::string& emit, const std::string& qualified,
                            double constant_tolerance, double gain_tolerance) {
  test::TempDir dir;
  const Compiled c = compile(dir, chain_spec(emit));
  const std::vector<double> y = run_state_driver(dir, c.header_name, qualified);
  const std::size_t p = 2, settled = 2000 * p, block = 50 * p;
  REQUIRE(y.size() == settled + 3 * block);

  // (1) From settle(u), step(u) returns the same y at every step, the discrete DC gain times u
  // (here 1.5 N on the outer mass: the closed form x1 = 1.5/k, x2 = 3/k with k = 1000 N/m).
  const Matrix gain = discrete_dc_gain(c.output.discrete);
  const double expected[2] = {gain(0, 0) * 1.5, gain(1, 0) * 1.5};
  CHECK(expected[0] == doctest::Approx(1.5e-3).epsilon(1e-9));
  CHECK(expected[1] == doctest::Approx(3.0e-3).epsilon(1e-9));
  double drift = 0.0, off = 0.0;
  for (std::size_t k = 0; k < 2000; ++k) {
    for (std::size_t i = 0; i < p; ++i) {
      drift = std::max(drift, std::abs(y[k * p + i] - y[i]) / std::abs(y[i]));
      off = std::max(off, std::abs(y[k * p + i] - expected[i]) / std::abs(expected[i]));
    }
  }
  CHECK(drift <= constant_tolerance);
  CHECK(off <= gain_tolerance);

  // (2) set_state(saved) and reset(saved) repeat the saved trajectory bit for bit.
  for (std::size_t i = 0; i < block; ++i) {
    CHECK(y[settled + block + i] == y[settled + i]);
    CHECK(y[settled + 2 * block + i] == y[settled + i]);
  }
}

// The mode lines of a header: (frequency Hz, damping) per pair and s per real pole, and the
// count of poles at s = 0.
struct ListedModes {
  std::vector<std::pair<double, double>> pairs;
  std::vector<double> reals;
  int at_origin = 0;
};

ListedModes listed_modes(const std::string& header) {
  ListedModes out;
  const std::regex pair(R"(^//\s+\d+\s+(\S+) Hz, damping ratio (\S+))");
  const std::regex real(R"(^//\s+\d+\s+real pole s = (\S+) 1/s)");
  const std::regex origin(R"(^//\s+(\d+) poles? at s = 0:)");
  std::istringstream in(header);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, pair))
      out.pairs.emplace_back(std::stod(m[1]), std::stod(m[2]));
    else if (std::regex_search(line, m, real))
      out.reals.push_back(std::stod(m[1]));
    else if (std::regex_search(line, m, origin))
      out.at_origin = std::stoi(m[1]);
  }
  return out;
}

// The listed modes are the eigenvalues of A, computed here by Eigen's EigenSolver: each pair
// λ = σ ± jω as (|λ|/2π, −σ/|λ|), each real pole as itself, in ascending frequency, to the six
// (frequency, pole) and four (damping) digits the header prints.
void check_modes_match(const ListedModes& listed, const Matrix& A) {
  const Eigen::VectorXcd eig = Eigen::EigenSolver<Matrix>(A, false).eigenvalues();
  std::vector<std::pair<double, double>> pairs;
  std::vector<double> reals;
  for (const auto& l : eig) {
    if (l.imag() > 0.0)
      pairs.emplace_back(std::abs(l) / (2 * std::numbers::pi), -l.real() / std::abs(l));
    else if (l.imag() == 0.0)
      reals.push_back(l.real());
  }
  std::sort(pairs.begin(), pairs.end());
  std::sort(reals.begin(), reals.end(), [](double a, double b) { return -a < -b; });
  REQUIRE(listed.pairs.size() == pairs.size());
  REQUIRE(listed.reals.size() == reals.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    CHECK(listed.pairs[i].first == doctest::Approx(pairs[i].first).epsilon(1e-5));
    CHECK(listed.pairs[i].second == doctest::Approx(pairs[i].second).epsilon(1e-3));
  }
  for (std::size_t i = 0; i < reals.size(); ++i)
    CHECK(listed.reals[i] == doctest::Approx(reals[i]).epsilon(1e-5));
}

}  // namespace

TEST_CASE("generated header: settle(u) holds y at the discrete DC gain, set_state round trip") {
  // Double: the fixed point is exact to rounding, so y stays within a few ulps of its first
  // value and of the DC gain (solved independently, in other coordinates). Measured: drift 0
  // (modal, dense) and 3.9e-15 (schur), 1.7e-15 to 6.2e-15 off the gain; the limits leave
  // about two orders of headroom.
  SUBCASE("modal") {
    check_settle_and_state("{name: ChainModal, scalar: double, realization: modal}", "ChainModal",
                           1e-13, 1e-12);
  }
  SUBCASE("dense") {
    check_settle_and_state("{name: ChainDense, scalar: double, realization: dense}", "ChainDense",
                           1e-13, 1e-12);
  }
  SUBCASE("schur") {
    check_settle_and_state("{name: ChainSchur, scalar: double, realization: schur}", "ChainSchur",
                           1e-13, 1e-12);
  }
  SUBCASE("modal float") {
    // Float: kSettle, C and every update round to 24 bits (ε = 6e-8). Measured: y does not
    // change at all from step to step, and is 8.6e-8 off the DC gain (about 1.5 ε); the limits
    // allow 16 ε for either.
    check_settle_and_state("{name: ChainFloat, scalar: float, realization: modal}", "ChainFloat",
                           1e-6, 1e-6);
  }
}

TEST_CASE("generated header states units, the step contract and the modes of the model") {
  test::TempDir dir;
  // The shipped chain with its units stated in signals.yaml (its comment says N and m).
  const auto model = dir / "chain";
  std::filesystem::copy(kChain, model);
  std::ofstream(model / "signals.yaml", std::ios::app)
      << "input_units: [N]\noutput_units: [m, m]\n";
  const Compiled c = compile(dir, "model: " + model.string() +
                                      "\ninputs: [force]\noutputs: [x1, x2]\n"
                                      "discretize: {sample_time: 1.0e-4, method: zoh}\n"
                                      "emit: {name: Chain, realization: modal}\n");
  CHECK(c.header.find(R"(kInputUnits[kInputs] = {"N"};)") != std::string::npos);
  CHECK(c.header.find(R"(kOutputUnits[kOutputs] = {"m", "m"};)") != std::string::npos);
  CHECK(c.header.find("step(u, y): first y = y[k] = C x[k] + D u[k] from the state x[k] held "
                      "before the") != std::string::npos);
  CHECK(c.header.find("void settle(const Scalar* u) noexcept") != std::string::npos);
  CHECK(c.header.find("void set_state(const Scalar* x) noexcept") != std::string::npos);
  CHECK(c.header.find("void reset(const Scalar* x0) noexcept") != std::string::npos);
  // Unreduced: the modes of the model as read, closed form (models/two_mass_chain/README.md).
  const ListedModes listed = listed_modes(c.header);
  REQUIRE(listed.pairs.size() == 2);
  CHECK(listed.pairs[0].first == doctest::Approx(3.11052).epsilon(1e-5));
  CHECK(listed.pairs[0].second == doctest::Approx(0.0195440).epsilon(1e-4));
  CHECK(listed.pairs[1].first == doctest::Approx(8.14344).epsilon(1e-5));
  CHECK(listed.pairs[1].second == doctest::Approx(0.0511667).epsilon(1e-4));
  check_modes_match(listed, c.output.reduced.A);
  CHECK(c.header.find("Reduction (") == std::string::npos);  // nothing was dropped
}

TEST_CASE("generated header of a reduced model lists the reduced model's modes and the bound") {
  test::TempDir dir;
  const Compiled c = compile(
      dir, chain_spec("{name: Chain3, realization: modal}", "reduce: {method: bfsr, order: 3}\n"));
  REQUIRE(c.output.reduction);
  REQUIRE(c.output.reduced.states() == 3);
  const ListedModes listed = listed_modes(c.header);
  CHECK(listed.pairs.size() + listed.reals.size() == 2);  // one pair and one real pole
  check_modes_match(listed, c.output.reduced.A);
  CHECK(c.header.find("Kept modes of the reduced continuous model") != std::string::npos);
  CHECK(c.header.find("Reduction (bfsr): kept the 3 largest of these HSVs") != std::string::npos);
  // The bound is 2 Σ of the dropped σ, recomputed from the reduction's σ.
  const Vector& hsv = c.output.reduction->hsv;
  const double bound = 2.0 * hsv.tail(hsv.size() - 3).sum();
  CHECK(c.header.find(fmt::format("2 x sum of the dropped HSVs: {:.6e}", bound)) !=
        std::string::npos);
}

TEST_CASE("generated header of a model with a rigid-body mode has no settle() and says why") {
  // A free mass with viscous damping, x'' = F - 2 x': poles 0 (rigid body) and -2 1/s.
  test::TempDir dir;
  const auto model = dir / "free_mass";
  std::filesystem::create_directories(model);
  std::ofstream(model / "A.mtx") << "%%MatrixMarket matrix array real general\n2 2\n0\n0\n1\n-2\n";
  std::ofstream(model / "B.mtx") << "%%MatrixMarket matrix array real general\n2 1\n0\n1\n";
  std::ofstream(model / "C.mtx") << "%%MatrixMarket matrix array real general\n1 2\n1\n0\n";
  const Compiled c =
      compile(dir, "model: " + model.string() +
                       "\ndiscretize: {sample_time: 1.0e-3, method: zoh}\n"
                       "emit: {name: FreeMass, realization: dense, c_wrapper: true}\n");
  CHECK(c.header.find("void settle(") == std::string::npos);
  CHECK(c.header.find("// No settle(u): I - Ad is singular to working precision") !=
        std::string::npos);
  const ListedModes listed = listed_modes(c.header);
  CHECK(listed.at_origin == 1);
  REQUIRE(listed.reals.size() == 1);
  CHECK(listed.reals[0] == doctest::Approx(-2.0).epsilon(1e-9));
  CHECK(listed.pairs.empty());
  // The C wrapper leaves it out too; both still compile with the contract's flags.
  REQUIRE(c.output.files.count("FreeMass_c.h") == 1);
  CHECK(c.output.files.at("FreeMass_c.h").find("void FreeMass_c_settle(") == std::string::npos);
  CHECK(c.output.files.at("FreeMass_c.h").find("No FreeMass_c_settle()") != std::string::npos);
  CHECK(c.output.files.at("FreeMass_c.h").find("FreeMass_c_set_state(") != std::string::npos);
  std::ofstream(dir / "driver.cpp")
      << "#include \"FreeMass_c.cpp\"\n"
         "int main() { FreeMass_c m; FreeMass_c_reset(&m);\n"
         "  const double x[2] = {1, 2}; FreeMass_c_set_state(&m, x);\n"
         "  double u = 0, y = 0; FreeMass_c_step(&m, &u, &y);\n"
         "  return y == 1.0 ? 0 : 1; }\n";
  const auto build = test::build_driver(dir.path());
  REQUIRE_MESSAGE(build.exit_code == 0, (build.out + build.err));
  CHECK(test::run_command("cd '" + dir.path().string() + "' && ./driver").exit_code == 0);
}
