// Names never break the generated code (issue 17): signal names that are keywords, macros of
// the standard headers, the generated code's own identifiers, the names of the structs that hold
// them, equal up to case, or that hold trigraphs and quotes, in a model folder whose name holds
// a line break, a trigraph and a trailing backslash, give headers and C interfaces that compile
// warning-free under g++ and clang-14, in the ISO and GNU modes, with trigraphs on and off, after
// the standard headers that define those macros; a C program and a C++ program use every
// identifier and read back every name. emit.name and emit.namespace that cannot work are
// refused at their line and column.
#include <doctest/doctest.h>

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "emit/c_wrapper.hpp"
#include "emit/comment_text.hpp"
#include "emit/generated_identifiers.hpp"
#include "emit/number_format.hpp"
#include "io/model_folder.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rtmor;

const std::vector<std::string> kHostileInputs = {"force",
                                                 "FORCE",
                                                 "Input",
                                                 "Output",
                                                 "class",
                                                 "restrict",
                                                 "NULL",
                                                 "errno",
                                                 "EOF",
                                                 "assert",
                                                 "stdin",
                                                 "unix",
                                                 "linux",
                                                 "a__b",
                                                 "rate ?\?/ hi",
                                                 "say \"hi\" \\",
                                                 "Scalar",
                                                 "reset",
                                                 "step",
                                                 "x_",
                                                 "kStates",
                                                 "main",
                                                 "1st mode",
                                                 "std",
                                                 "INT8_MAX",
                                                 "M_PI",
                                                 "F\xc3\xbc\xc3\x9f"
                                                 "e",
                                                 "?\?=",
                                                 "__x",
                                                 "i",
                                                 "next",
                                                 "u"};
const std::vector<std::string> kHostileOutputs = {
    "Output", "output", "OUTPUT", "Input", "y?\?/", "EOF", "kOutputs", "errno", "\xce\xb4 [mm]"};

// Identifiers the rules must give (docs/spec.md), written out here rather than derived.
const std::vector<std::pair<std::string, int>> kExpectedInputs = {
    {"force", 0},     {"FORCE_2", 1}, {"Input_", 2},      {"Output", 3}, {"class_", 4},
    {"restrict_", 5}, {"NULL_", 6},   {"errno_", 7},      {"EOF_", 8},   {"assert_", 9},
    {"stdin_", 10},   {"unix_", 11},  {"linux_", 12},     {"a_b", 13},   {"rate_hi", 14},
    {"say_hi", 15},   {"Scalar", 16}, {"reset", 17},      {"step", 18},  {"x", 19},
    {"kStates", 20},  {"main", 21},   {"s_1st_mode", 22}, {"std_", 23},  {"INT8_MAX_", 24},
    {"M_PI_", 25},    {"F_e", 26},    {"signal", 27},     {"x_2", 28},   {"i", 29},
    {"next", 30},     {"u", 31}};
const std::vector<std::pair<std::string, int>> kExpectedOutputs = {
    {"Output_", 0}, {"output", 1},   {"OUTPUT_2", 2}, {"Input", 3}, {"y", 4},
    {"EOF_", 5},    {"kOutputs", 6}, {"errno_", 7},   {"mm", 8}};

// A stable model with the hostile names, 3 states, and a D term (so that the D loop exists).
StateSpace hostile_model() {
  const Index m = static_cast<Index>(kHostileInputs.size());
  const Index p = static_cast<Index>(kHostileOutputs.size());
  StateSpace g;
  g.A = Matrix(3, 3);
  g.A << -1.0, 2.0, 0.0, -2.0, -1.0, 0.0, 0.0, 0.5, -4.0;
  g.B = Matrix(3, m);
  g.C = Matrix(p, 3);
  g.D = Matrix(p, m);
  for (Index j = 0; j < m; ++j)
    g.B.col(j) << 1.0 + 0.1 * static_cast<double>(j), -0.5, 0.25;
  for (Index i = 0; i < p; ++i)
    g.C.row(i) << 1.0, 0.1 * static_cast<double>(i), -0.3;
  g.D.setConstant(0.01);
  g.input_names = kHostileInputs;
  g.output_names = kHostileOutputs;
  g.state_names = {"x1", "x2", "x3"};
  return g;
}

// The compilers to try: the project's, and clang-14 when installed.
std::vector<std::string> cxx_compilers() {
  std::vector<std::string> out = {RTMOR_TEST_CXX};
  if (test::run_command("command -v clang++-14").exit_code == 0)
    out.emplace_back("clang++-14");
  return out;
}

const std::string kContractFlags =
    "-Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wsign-conversion -Werror -fno-exceptions "
    "-fno-rtti";
// ISO C++17 (trigraphs ignored, -Wtrigraphs warns about them) and GNU C++17 with trigraphs on
// (unix and linux are macros there).
const std::vector<std::string> kCxxModes = {"-std=c++17", "-std=gnu++17 -trigraphs"};

// Every header whose macros could meet a signal identifier, then the generated header.
const char* kStandardHeaders = R"(#include <cassert>
#include <cerrno>
#include <cfloat>
#include <climits>
#include <clocale>
#include <cmath>
#include <csetjmp>
#include <csignal>
#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <unistd.h>
)";

// A C++ program that checks every expected identifier's index at compile time and every name
// against names.txt (one name a line: inputs, then outputs) at run time, and steps the model.
std::string cpp_driver(const std::string& header, const std::string& qualified) {
  std::string checks;
  for (const auto& [id, index] : kExpectedInputs)
    checks += fmt::format("static_assert(Model::Input::{} == {}, \"{}\");\n", id, index, id);
  for (const auto& [id, index] : kExpectedOutputs)
    checks += fmt::format("static_assert(Model::Output::{} == {}, \"{}\");\n", id, index, id);
  return fmt::format(R"({0}
#include "{1}"

using Model = {2};
{3}
int main() {{
  std::FILE* file = std::fopen("names.txt", "r");
  if (file == nullptr) return 2;
  char line[256];
  for (int i = 0; i < Model::kInputs + Model::kOutputs; ++i) {{
    if (std::fgets(line, sizeof line, file) == nullptr) return 3;
    line[std::strcspn(line, "\n")] = '\0';
    const char* name = i < Model::kInputs ? Model::kInputNames[i]
                                           : Model::kOutputNames[i - Model::kInputs];
    if (std::strcmp(line, name) != 0) return 10 + i;
  }}
  std::fclose(file);
  Model model;
  Model::Scalar u[Model::kInputs] = {{}}, y[Model::kOutputs];
  u[Model::Input::FORCE_2] = Model::Scalar(1);
  model.reset();
  for (int k = 0; k < 10; ++k) model.step(u, y);
  std::printf("%.17g\n", static_cast<double>(y[Model::Output::Output_]));
  return 0;
}}
)",
                     kStandardHeaders, header, qualified, checks);
}

// The same through the C interface with prefix `p` in `header`, of scalar type `scalar`.
std::string c_driver(const std::string& p, const std::string& header, const std::string& scalar) {
  std::string macro;
  for (const char c : p)
    macro += static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
  std::string checks;
  for (const auto& [id, index] : kExpectedInputs) {
    std::string upper;
    for (const char c : id)
      upper += static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
    checks += fmt::format("  if ({}_INPUT_{} != {}) return 50;\n", macro, upper, index);
  }
  return fmt::format(R"(#include <assert.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "{0}"

int main(void) {{
  {1} model;
  {4} u[{2}_INPUTS], y[{2}_OUTPUTS];
  char line[256];
  int i, k;
  FILE* file = fopen("names.txt", "r");
  if (file == NULL) return 2;
  for (i = 0; i < {2}_INPUTS + {2}_OUTPUTS; ++i) {{
    const char* name = i < {2}_INPUTS ? {1}_input_name(i) : {1}_output_name(i - {2}_INPUTS);
    if (fgets(line, sizeof line, file) == NULL) return 3;
    line[strcspn(line, "\n")] = '\0';
    if (name == NULL || strcmp(line, name) != 0) return 10 + i;
  }}
  fclose(file);
{3}  if ({2}_OUTPUT_OUTPUT_ != 0 || {2}_OUTPUT_OUTPUT_2 != 2) return 51;
  for (i = 0; i < {2}_INPUTS; ++i) u[i] = 0;
  u[{2}_INPUT_FORCE_2] = 1;
  {1}_reset(&model);
  for (k = 0; k < 10; ++k) {1}_step(&model, u, y);
  printf("%.17g\n", (double)y[{2}_OUTPUT_OUTPUT_]);
  return 0;
}}
)",
                     header, p, macro, checks, scalar);
}

std::string quoted(const fs::path& path) {
  return "'" + path.string() + "'";
}

// Compiles the hostile model with `emit` into `out` through the CLI, builds the header with
// every compiler and mode, runs the C++ program, and (c_wrapper) the C program linked with the
// C interface; both print the same y.
void check_hostile_build(const std::string& emit, const std::string& name, const std::string& p,
                         const std::string& qualified, const std::string& scalar = "double") {
  const test::TempDir temp;
  // A model folder whose name holds a line break, a trigraph and a trailing backslash: the
  // name reaches the header's provenance comment twice ("Source:" and "model:").
  const fs::path folder = temp.path() / "hostile\n?\?(model\\";
  write_model_folder(hostile_model(), folder);
  const fs::path out = temp.path() / "out";
  {
    std::ofstream spec(temp.path() / "spec.yaml");
    spec << "model: \"" << temp.path().string() << "/hostile\\n?\?(model\\\\\"\n"
         << "discretize: {sample_time: 1.0e-3, method: zoh}\n"
         << "emit: " << emit << "\n";
  }
  const auto cli =
      test::run_rtmor("compile " + quoted(temp.path() / "spec.yaml") + " -o " + quoted(out));
  REQUIRE_MESSAGE(cli.exit_code == 0, cli.err);
  // compile prints a note per renamed signal, and the header lists the same notes.
  CHECK(cli.out.find("identifier   input 'FORCE' is Input::FORCE_2: FORCE is the identifier of "
                     "input 'force' up to case (the C interface upper-cases identifiers)") !=
        std::string::npos);
  CHECK(cli.out.find("identifier   input 'class' is Input::class_: 'class' is a C++ keyword") !=
        std::string::npos);
  const std::string header = test::slurp(out / (name + ".hpp"));
  for (const char* needle :
       {"// Identifiers that are not the signal's name:",
        "//   input 'Input' is Input::Input_: 'Input' is the name of the struct that holds it",
        "//   output 'y?\\077/' is Output::y: ", "//   model: hostile ?\\077(model\\134\n",
        "kInputNames[kInputs] = {\"force\", \"FORCE\", ",
        "\"rate ?\\?/ hi\", \"say \\\"hi\\\" \\\\\""}) {
    CHECK_MESSAGE(header.find(needle) != std::string::npos, needle);
  }
  CHECK(header.find("?\?") == std::string::npos);

  {
    std::ofstream names(out / "names.txt", std::ios::binary);
    for (const auto& n : kHostileInputs)
      names << n << "\n";
    for (const auto& n : kHostileOutputs)
      names << n << "\n";
  }
  std::ofstream(out / "driver.cpp") << cpp_driver(name + ".hpp", qualified);
  const std::string d = quoted(out);
  std::string printed;
  for (const auto& cxx : cxx_compilers()) {
    for (const auto& mode : kCxxModes) {
      const auto build = test::run_command(fmt::format(
          "cd {} && '{}' {} {} -O1 driver.cpp -o driver", d, cxx, mode, kContractFlags));
      INFO(cxx, " ", mode);
      REQUIRE_MESSAGE(build.exit_code == 0, build.err);
      const auto run = test::run_command("cd " + d + " && ./driver");
      REQUIRE_MESSAGE(run.exit_code == 0, run.exit_code);
      if (printed.empty())
        printed = run.out;
      CHECK(run.out == printed);
    }
  }
  if (p.empty())
    return;
  // The C interface: its header as C99 and GNU C11 after the C library's headers, its source
  // with the contract's flags, a C program linked with both.
  std::ofstream(out / "main.c") << c_driver(p, name + "_c.h", scalar);
  for (const char* mode : {"-std=c99", "-std=gnu11"}) {
    const auto c_build = test::run_command(
        fmt::format("cd {} && '{}' -x c {} -Wall -Wextra -Wpedantic -Werror -c main.c -o main.o", d,
                    RTMOR_TEST_CC, mode));
    INFO(mode);
    REQUIRE_MESSAGE(c_build.exit_code == 0, c_build.err);
  }
  for (const auto& cxx : cxx_compilers()) {
    for (const auto& mode : kCxxModes) {
      const auto build = test::run_command(
          fmt::format("cd {} && '{}' {} {} -c '{}_c.cpp' -o wrapper.o && '{}' main.o wrapper.o -o "
                      "via_c",
                      d, cxx, mode, kContractFlags, name, cxx));
      INFO(cxx, " ", mode);
      REQUIRE_MESSAGE(build.exit_code == 0, build.err);
      const auto run = test::run_command("cd " + d + " && ./via_c");
      REQUIRE_MESSAGE(run.exit_code == 0, run.exit_code);
      CHECK(run.out == printed);
    }
  }
}

// `rtmor compile` of a spec with `emit` for the shipped chain: exit 2, the message at the
// emit value's line (3) with `fragment`, and nothing written.
void check_refused(const std::string& emit, const std::string& fragment) {
  const test::TempDir temp;
  std::ofstream(temp / "spec.yaml") << "model: " << RTMOR_SOURCE_DIR << "/models/two_mass_chain\n"
                                    << "discretize: {sample_time: 1.0e-3}\n"
                                    << "emit: " << emit << "\n";
  const auto cli =
      test::run_rtmor("compile " + quoted(temp / "spec.yaml") + " -o " + quoted(temp / "out"));
  INFO(emit);
  CHECK(cli.exit_code == 2);
  CHECK_MESSAGE(cli.err.find("spec.yaml:3:") != std::string::npos, cli.err);
  CHECK_MESSAGE(cli.err.find(fragment) != std::string::npos, cli.err);
  CHECK_FALSE(fs::exists(temp / "out"));
}

}  // namespace

TEST_CASE("generated names: hostile signal names build as C++ and through the C interface") {
  // Modal form, global namespace, with the C interface (its struct is M_c).
  check_hostile_build("{name: Names, realization: modal, c_wrapper: true}", "Names", "Names_c",
                      "Names");
}

TEST_CASE("generated names: hostile signal names build in the dense and schur forms too") {
  check_hostile_build(
      "{name: Names, namespace: rig::names, realization: dense, scalar: float, "
      "c_wrapper: true}",
      "Names", "rig_names_Names", "rig::names::Names", "float");
  check_hostile_build("{name: Model, realization: schur}", "Model", "", "Model");
}

TEST_CASE(
    "generated names: emit.name and emit.namespace that cannot work are refused at their "
    "line") {
  // Each of these compiled before (exit 0) and gave a header that does not build.
  check_refused("{name: reset}", "'reset' is a member of the generated class");
  check_refused("{name: step}", "'step' is a member of the generated class");
  check_refused("{name: Scalar}", "'Scalar' is a member of the generated class");
  check_refused("{name: Input}", "'Input' is a member of the generated class");
  check_refused("{name: \"NULL\"}", "'NULL' is a macro of <stddef.h>");
  check_refused("{name: std}", "'std' is a namespace reserved by the C++ standard");
  check_refused("{name: main}", "'main' is the entry point of every program");
  check_refused("{name: errno}", "'errno' is a macro of <errno.h>");
  check_refused("{name: class}", "'class' is a C++ keyword");
  check_refused("{name: _Model}", "not an identifier");
  check_refused("{name: Model_}", "not an identifier");
  check_refused("{name: a__b}", "not an identifier");
  check_refused("{name: size_t}", "ends in _t");
  check_refused("{name: NUL}", "'NUL' is a device name on Windows");
  check_refused("{name: " + std::string(5000, 'A') + "}",
                "it is 5000 characters long; the limit is 64");
  check_refused("{name: M, namespace: rig::Model}",
                "'Model' is a name at file scope in the C interface's source");
  check_refused("{name: M, namespace: rig::std}", "'std' is a namespace reserved");
  check_refused("{name: M, namespace: \"::rig\"}", "has an empty component");
  check_refused("{name: M, namespace: \"rig::\"}", "has an empty component");
  check_refused("{name: M, namespace: " + std::string(200, 'n') + "}",
                "it is 200 characters long; the limit is 128");
  // The C prefix of namespace thread and class local is a keyword; of model::in a name of the
  // C interface's source; of M::PI a macro of <math.h>.
  check_refused("{name: local, namespace: thread, c_wrapper: true}",
                "the C prefix thread_local: 'thread_local' is a C++ keyword");
  check_refused("{name: in, namespace: model, c_wrapper: true}",
                "the C prefix 'model_in' is a name at file scope");
  check_refused("{name: PI, namespace: M, c_wrapper: true}", "'M_PI' is a macro of <math.h>");
}

TEST_CASE("generated names: the rules for class names, namespaces and C prefixes") {
  // Every identifier of the generated code is closed to the class name, but Model (its alias in
  // the C interface's source, which for a class Model names the class itself).
  for (const auto& group : kGeneratedIdentifiers) {
    for (const auto name : group.names) {
      if (name != "Model")
        CHECK_MESSAGE(class_name_problem(name), name);
      if (group.closed_to_namespaces)
        CHECK_MESSAGE(namespace_problem("rig::" + std::string(name)), name);
    }
  }
  CHECK_FALSE(class_name_problem("Washer1Dof"));
  CHECK_FALSE(class_name_problem("Model"));  // the C interface's alias then names the class
  CHECK_FALSE(class_name_problem(std::string(kMaxClassNameLength, 'M')));
  CHECK(class_name_problem(std::string(kMaxClassNameLength + 1, 'M')));
  CHECK(class_name_problem("kInputNames"));
  CHECK(class_name_problem("x_"));
  CHECK(class_name_problem("con"));  // Windows device names ignore case
  CHECK(class_name_problem("COM7"));
  CHECK_FALSE(class_name_problem("COM10"));
  CHECK_FALSE(namespace_problem(""));
  CHECK_FALSE(namespace_problem("rig::washer"));
  // Members and locals of the class hide a namespace of their name, so these are fine.
  CHECK_FALSE(namespace_problem("a::b::c"));
  CHECK_FALSE(namespace_problem("reset::Scalar"));
  CHECK(namespace_problem("rig::main"));
  CHECK(namespace_problem("rig::kOutputNames"));
  CHECK(namespace_problem("rig:::washer"));
  CHECK(namespace_problem("rig::1dof"));
  EmitOptions options;
  options.name = "Washer";
  CHECK_FALSE(c_prefix_problem(options));
  options.name_space = "rig";
  CHECK_FALSE(c_prefix_problem(options));
  options.name_space = "dynamic";
  options.name = "cast";
  CHECK(c_prefix_problem(options));
  options.name_space = "SIG";
  options.name = "DFL";
  CHECK(c_prefix_problem(options));
}

TEST_CASE(
    "generated names: comment text and string literals hold no trigraph, no line break and "
    "no splicing backslash") {
  CHECK(comment_text("plain text, UTF-8 F\xc3\xbc\xc3\x9f"
                     "e") ==
        "plain text, UTF-8 F\xc3\xbc\xc3\x9f"
        "e");
  CHECK(comment_text("a?\?/") == "a?\\077/");
  CHECK(comment_text("?\?\?=") == "?\\077\\077=");
  CHECK(comment_text("dir\\") == "dir\\134");
  CHECK(comment_text("two\nlines\r") == "two lines ");
  CHECK(comment_text("tab\tbell\a") == "tab\tbell\\007");
  CHECK(comment_text("bad \xff byte") == "bad \\377 byte");
  CHECK(comment_text("cut \xe2\x82") == "cut \\342\\202");
  CHECK(string_literal("?\?/") == "\"?\\?/\"");
  CHECK(string_literal("a?b?\?") == "\"a?b?\\?\"");
  CHECK(string_literal("q\"\\") == "\"q\\\"\\\\\"");
}

TEST_CASE("generated names: the emitters' own identifiers are all listed") {
  // check_emitted_identifiers runs in every emit; here it must catch a name the list lacks and
  // ignore what comments, strings and #include lines hold.
  CHECK_NOTHROW(check_emitted_identifiers(
      "#pragma once\n#include <type_traits>\n// any words here\n/* and here */\n"
      "class M { void reset() noexcept { x_[0] = Scalar(1.5e-07f); } const char* s = \"w o r "
      "d\"; };\n",
      {"M"}, "test.hpp"));
  CHECK_THROWS_WITH_AS(check_emitted_identifiers("class M { int helper; };", {"M"}, "test.hpp"),
                       doctest::Contains("'helper' is not listed in kGeneratedIdentifiers"),
                       std::logic_error);
}
