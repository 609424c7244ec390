// Empty models through every command (issue 17, items 5 and 6): 0 states, 0 inputs, 0 outputs
// and both. Each command gives the correct output or a clear exit-2 message: never exit 3 with
// an internal text, never a crash or a sanitizer report (the ASan/UBSan build runs the same
// test), and nothing is written on an error.
//
// What is correct for a model without inputs or outputs: info, convert and discretize work on
// it (a 2 x 0 B stays 2 x 0; A_d is e^{AT}, checked against the closed form); its Hankel
// singular values are all 0 (no state is reachable and observed); a reduction therefore keeps
// no state and is refused; compile and compare refuse it (the generated code needs an input
// and an output). A model with 0 states is refused by every command when it is read.
#include <doctest/doctest.h>

#include <Eigen/LU>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/model_folder.hpp"
#include "support/error_message.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using namespace rtmor;
using rtmor::test::contains;
using rtmor::test::run_rtmor;

namespace {

std::string header(Index rows, Index cols) {
  return "%%MatrixMarket matrix array real general\n" + std::to_string(rows) + " " +
         std::to_string(cols) + "\n";
}

// A = [[0, 1], [-1, -2]] (a double pole at -1), with the B and C of the case.
struct EmptyCase {
  std::string name;
  Index inputs, outputs;
};

const EmptyCase kCases[] = {{"no_inputs", 0, 1}, {"no_outputs", 1, 0}, {"neither", 0, 0}};

std::filesystem::path write_case(const test::TempDir& dir, const EmptyCase& c) {
  const auto folder = dir / c.name;
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "A.mtx") << header(2, 2) << "0\n-1\n1\n-2\n";
  std::ofstream b(folder / "B.mtx");
  b << header(2, c.inputs);
  for (Index i = 0; i < 2 * c.inputs; ++i)
    b << (i % 2 == 1 ? "1\n" : "0\n");
  std::ofstream cm(folder / "C.mtx");
  cm << header(c.outputs, 2);
  for (Index i = 0; i < 2 * c.outputs; ++i)
    cm << (i < c.outputs ? "1\n" : "0\n");
  return folder;
}

std::filesystem::path write_no_states(const test::TempDir& dir) {
  const auto folder = dir / "no_states";
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "A.mtx") << header(0, 0);
  std::ofstream(folder / "B.mtx") << header(0, 1);
  std::ofstream(folder / "C.mtx") << header(1, 0);
  std::ofstream(folder / "D.mtx") << header(1, 1) << "2\n";
  return folder;
}

std::string q(const std::filesystem::path& p) {
  return "'" + p.string() + "'";
}

// What every run must satisfy, whatever it answers.
void check_clean(const test::CommandResult& r) {
  CHECK((r.exit_code == 0 || r.exit_code == 2));
  CHECK_FALSE(contains(r.err, "internal error"));
  CHECK_FALSE(contains(r.err, "Sanitizer"));
  CHECK_FALSE(contains(r.err, "runtime error"));
  CHECK_FALSE(contains(r.err, "nan"));
}

// e^{At} of A = [[0, 1], [-1, -2]]: e^{-t} [[1 + t, t], [-t, 1 - t]].
Matrix closed_form_exponential(double t) {
  Matrix e(2, 2);
  e << 1.0 + t, t, -t, 1.0 - t;
  return std::exp(-t) * e;
}

void write_spec(const std::filesystem::path& spec, const std::filesystem::path& model,
                const std::string& extra) {
  std::ofstream(spec) << "model: " << q(model) << "\n"
                      << extra << "discretize: {sample_time: 1.0e-3, method: zoh}\n"
                      << "emit: {name: M, dir: out}\n"
                      << "verify: {signals: [step], duration: 0.1, tolerances: "
                         "{hinf_relative: 1.0e-2}}\n";
}

}  // namespace

TEST_CASE("models without inputs or outputs: info, convert and discretize give the right output") {
  test::TempDir dir;
  for (const EmptyCase& c : kCases) {
    CAPTURE(c.name);
    const auto model = write_case(dir, c);

    const auto info = run_rtmor("info --json " + q(model));
    check_clean(info);
    REQUIRE(info.exit_code == 0);
    const auto json = nlohmann::json::parse(info.out);
    CHECK(json["states"] == 2);
    CHECK(json["inputs"] == c.inputs);
    CHECK(json["outputs"] == c.outputs);
    CHECK(json["poles"]["stable"] == 2);
    const auto text = run_rtmor("info " + q(model));
    check_clean(text);
    CHECK(text.exit_code == 0);
    CHECK(contains(text.out, "dc gain      " + std::to_string(c.outputs) + "x" +
                                 std::to_string(c.inputs) + " (no " +
                                 (c.inputs == 0 ? "inputs" : "outputs") + ")\n"));

    const auto converted = run_rtmor("convert " + q(model) + " -o " + q(dir / (c.name + "_c")));
    check_clean(converted);
    REQUIRE(converted.exit_code == 0);
    const StateSpace back = read_model_folder(dir / (c.name + "_c"));
    CHECK(back.inputs() == c.inputs);
    CHECK(back.outputs() == c.outputs);
    const auto script =
        run_rtmor("convert " + q(model) + " --to matlab -o " + q(dir / (c.name + ".m")));
    check_clean(script);
    CHECK(script.exit_code == 0);
    CHECK(contains(test::slurp(dir / (c.name + ".m")),
                   c.inputs == 0 ? "B = zeros(2, 0);" : "C = zeros(0, 2);"));

    for (const std::string method : {"zoh", "foh", "tustin"}) {
      CAPTURE(method);
      const auto out = dir / (c.name + "_" + method);
      const auto d = run_rtmor("discretize " + q(model) + " --sample-time 0.1 --method " + method +
                               " -o " + q(out));
      check_clean(d);
      REQUIRE(d.exit_code == 0);
      const StateSpace discrete = read_model_folder(out);
      CHECK(discrete.inputs() == c.inputs);
      CHECK(discrete.outputs() == c.outputs);
      Matrix expected = closed_form_exponential(0.1);
      if (method == "tustin") {  // (I - AT/2)^-1 (I + AT/2)
        Matrix A(2, 2);
        A << 0.0, 1.0, -1.0, -2.0;
        const Matrix I = Matrix::Identity(2, 2);
        expected = (I - 0.05 * A).inverse() * (I + 0.05 * A);
      }
      CHECK((discrete.A - expected).cwiseAbs().maxCoeff() <= 1e-15);
    }
  }
}

TEST_CASE("models without inputs or outputs: all HSVs are 0 and a reduction is refused") {
  test::TempDir dir;
  for (const EmptyCase& c : kCases) {
    CAPTURE(c.name);
    const auto model = write_case(dir, c);
    const auto dense = run_rtmor("hsv --json --dense " + q(model));
    check_clean(dense);
    REQUIRE(dense.exit_code == 0);
    CHECK(nlohmann::json::parse(dense.out)["hsv"] == nlohmann::json::array({0.0, 0.0}));
    const auto sparse = run_rtmor("hsv --json --sparse --quiet " + q(model));
    check_clean(sparse);
    REQUIRE(sparse.exit_code == 0);
    CHECK(nlohmann::json::parse(sparse.out)["hsv"] == nlohmann::json::array());

    for (const std::string path : {"--dense", "--sparse --quiet"}) {
      for (const std::string option : {"--order 1", "--hsv-tol 1e-3", "--error-budget 1e-6"}) {
        CAPTURE(path);
        CAPTURE(option);
        const auto out = dir / (c.name + "_r");
        const auto r =
            run_rtmor("reduce " + path + " " + q(model) + " " + option + " -o " + q(out));
        check_clean(r);
        CHECK(r.exit_code == 2);
        CHECK(contains(r.err,
                       "the reduction keeps no state: the model's input-output "
                       "behaviour has no dynamics to keep, all Hankel singular values "
                       "are 0"));
        CHECK_FALSE(std::filesystem::exists(out));
      }
    }
  }
}

TEST_CASE("models without inputs or outputs: compile and compare exit 2 with the reason") {
  test::TempDir dir;
  for (const EmptyCase& c : kCases) {
    CAPTURE(c.name);
    const auto model = write_case(dir, c);
    for (const std::string reduce : {"", "reduce: {order: 1}\n"}) {
      CAPTURE(reduce);
      write_spec(dir / "spec.yaml", model, reduce);
      const std::string expected = model.string() + ": the model has " + std::to_string(c.inputs) +
                                   " inputs and " + std::to_string(c.outputs) + " outputs";
      for (const std::string& options : std::vector<std::string>{
               "compile", "compile --check", "compare --json " + q(dir / "m.json"),
               "compare --no-emitted"}) {
        CAPTURE(options);
        const auto r = run_rtmor(options + " " + q(dir / "spec.yaml"));
        check_clean(r);
        CHECK(r.exit_code == 2);
        CHECK(contains(r.err, expected));
        CHECK(contains(r.err, "needs at least one input and one output"));
        CHECK_FALSE(std::filesystem::exists(dir / "m.json"));
        CHECK_FALSE(std::filesystem::exists(dir / "out"));
      }
    }
  }
}

TEST_CASE("a model with 0 states is refused by every command when it is read") {
  test::TempDir dir;
  const auto model = write_no_states(dir);
  write_spec(dir / "spec.yaml", model, "");
  const std::vector<std::string> commands = {
      "info " + q(model),
      "info --json " + q(model),
      "convert " + q(model) + " -o " + q(dir / "out"),
      "convert " + q(model) + " --to matlab -o " + q(dir / "out"),
      "discretize " + q(model) + " --sample-time 1e-3 -o " + q(dir / "out"),
      "hsv " + q(model),
      "hsv --sparse " + q(model),
      "reduce " + q(model) + " --order 1 -o " + q(dir / "out"),
      "reduce --sparse " + q(model) + " --order 1 -o " + q(dir / "out"),
      "compile " + q(dir / "spec.yaml"),
      "compare " + q(dir / "spec.yaml"),
  };
  for (const std::string& command : commands) {
    CAPTURE(command);
    const auto r = run_rtmor(command);
    check_clean(r);
    CHECK(r.exit_code == 2);
    CHECK(contains(r.err, model.string() + ": A is empty; a model needs at least one state"));
    CHECK_FALSE(std::filesystem::exists(dir / "out"));
  }
}
