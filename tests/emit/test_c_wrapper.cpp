// The C interface of a generated model: the header compiles as strict C99, the source under the
// generated-code flags, and a C program stepping the model through it prints exactly what a
// C++ program stepping the class prints.
#include <doctest/doctest.h>

#include <fmt/format.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>

#include "emit/c_wrapper.hpp"
#include "pipeline/compile.hpp"
#include "pipeline/spec.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rtmor;

// Writes the spec's generated files into `dir`.
void compile_into(const fs::path& spec_file, const fs::path& dir) {
  const CompileSpec spec = load_compile_spec(spec_file);
  const CompileOutput result = compile_model(spec);
  for (const auto& [name, text] : result.files)
    std::ofstream(dir / name, std::ios::binary) << text;
}

// Writes a compile spec for the shipped 1-DOF washer at 5 kHz with the given `emit:` mapping.
void write_washer_spec(const fs::path& spec_file, const std::string& emit) {
  std::ofstream(spec_file) << fmt::format(
      "model: {}/models/washer_1dof/washer_1dof\n"
      "discretize: {{sample_time: 2.0e-4, method: zoh}}\n"
      "emit: {}\n",
      RTMOR_SOURCE_DIR, emit);
}

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

}  // namespace

TEST_CASE("C wrapper: prefix from namespace and class name") {
  EmitOptions options;
  options.name = "Washer1Dof";
  options.name_space = "rig::washer";
  CHECK(c_prefix(options) == "rig_washer_Washer1Dof");
  // In the global namespace the struct must not take the class's name (both are global there).
  options.name_space.clear();
  CHECK(c_prefix(options) == "Washer1Dof_c");
}

namespace {

// Compiles the 1-DOF washer with `emit` (c_wrapper: true), then a C99 program that steps it
// through the C interface with prefix `p` and a C++ program that steps the class `qualified`,
// and checks that both print the same outputs. The C++ program includes the C header too,
// which a C++ user of both interfaces may do.
void check_c_steps_like_cpp(const std::string& emit, const std::string& p,
                            const std::string& qualified) {
  const test::TempDir temp;
  const fs::path& dir = temp.path();
  const fs::path spec_file = dir / "spec.yaml";
  write_washer_spec(spec_file, emit);
  compile_into(spec_file, dir);
  REQUIRE(fs::exists(dir / "Washer1Dof_c.h"));
  REQUIRE(fs::exists(dir / "Washer1Dof_c.cpp"));
  std::string macro = p;
  for (char& c : macro)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));

  std::ofstream(dir / "main_c.c") << fmt::format(R"(#include <stdio.h>
#include <string.h>
#include "Washer1Dof_c.h"
int main(void) {{
  {0} model;
  double u[{1}_INPUTS], y[{1}_OUTPUTS];
  int k, i;
  if (strcmp({0}_input_name(0), "strut_force") != 0) return 3;
  if ({0}_output_name({1}_OUTPUTS) != NULL) return 4;
  {0}_reset(&model);
  for (k = 0; k < 2000; ++k) {{
    u[{1}_INPUT_STRUT_FORCE] = k < 1000 ? 50.0 : -20.0;
    {0}_step(&model, u, y);
    for (i = 0; i < {1}_OUTPUTS; ++i) printf("%.17g\n", y[i]);
  }}
  return 0;
}}
)",
                                                 p, macro);
  std::ofstream(dir / "main_cpp.cpp") << fmt::format(R"(#include <cstdio>
#include "Washer1Dof.hpp"
#include "Washer1Dof_c.h"
int main() {{
  using Model = {};
  Model model;
  double u[Model::kInputs], y[Model::kOutputs];
  model.reset();
  for (int k = 0; k < 2000; ++k) {{
    u[Model::Input::strut_force] = k < 1000 ? 50.0 : -20.0;
    model.step(u, y);
    for (int i = 0; i < Model::kOutputs; ++i) std::printf("%.17g\n", y[i]);
  }}
  return 0;
}}
)",
                                                     qualified);
  const std::string d = quoted(dir);
  const std::string cxx_flags =
      "-std=c++17 -O2 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wsign-conversion -Werror "
      "-fno-exceptions -fno-rtti";
  const auto c_object = test::run_command(fmt::format(
      "cd {} && '{}' -x c -std=c99 -Wall -Wextra -Wpedantic -Werror -c main_c.c -o main_c.o", d,
      RTMOR_TEST_CC));
  INFO(c_object.out, c_object.err);
  REQUIRE(c_object.exit_code == 0);
  const auto wrapper = test::run_command(fmt::format(
      "cd {} && '{}' {} -c Washer1Dof_c.cpp -o Washer1Dof_c.o && '{}' main_c.o Washer1Dof_c.o "
      "-o via_c && '{}' {} main_cpp.cpp -o via_cpp",
      d, RTMOR_TEST_CXX, cxx_flags, RTMOR_TEST_CXX, RTMOR_TEST_CXX, cxx_flags));
  INFO(wrapper.out, wrapper.err);
  REQUIRE(wrapper.exit_code == 0);
  const auto via_c = test::run_command("cd " + d + " && ./via_c");
  const auto via_cpp = test::run_command("cd " + d + " && ./via_cpp");
  REQUIRE(via_c.exit_code == 0);
  REQUIRE(via_cpp.exit_code == 0);
  CHECK(via_c.out.size() > 2000 * 2);
  CHECK(via_c.out == via_cpp.out);
}

}  // namespace

TEST_CASE("C wrapper: a C99 program steps the model bit for bit like the C++ class") {
  check_c_steps_like_cpp(
      "{name: Washer1Dof, namespace: rig::washer, scalar: double, c_wrapper: true}",
      "rig_washer_Washer1Dof", "rig::washer::Washer1Dof");
}

TEST_CASE(
    "C wrapper: without a namespace it builds (struct Washer1Dof_c) and steps like the class") {
  // Issue 17: the struct took the class's name, so Washer1Dof_c.cpp (which includes both
  // headers) redefined the class.
  check_c_steps_like_cpp("{name: Washer1Dof, scalar: double, c_wrapper: true}", "Washer1Dof_c",
                         "Washer1Dof");
}

TEST_CASE("C wrapper: emit.c_wrapper must be a boolean, and is off by default") {
  const test::TempDir temp;
  const fs::path& dir = temp.path();
  const fs::path spec_file = dir / "spec.yaml";
  write_washer_spec(spec_file, "{name: W}");
  CHECK_FALSE(load_compile_spec(spec_file).c_wrapper);
  CHECK(compile_model(load_compile_spec(spec_file)).files.size() == 1);
  write_washer_spec(spec_file, "{name: W, c_wrapper: yes please}");
  try {
    (void)load_compile_spec(spec_file);
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    const std::string message = e.what();
    CHECK(message.find("spec.yaml:3") != std::string::npos);
    CHECK(message.find("true or false") != std::string::npos);
  }
}
