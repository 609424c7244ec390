// Compiling and running a generated header inside the test suite.
//
// The header is compiled with the compiler CMake found (RTMOR_TEST_CXX) and the flags of the
// generated-code contract, -std=c++17 -Wall -Wextra -Wpedantic -Wconversion -Wshadow
// -Wsign-conversion -Werror -fno-exceptions -fno-rtti, into a driver that replaces malloc and
// the global operator new with counting versions, feeds the model the inputs of a file, and
// prints the outputs and how many allocations happened while it was stepping.
#pragma once

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "model/state_space.hpp"
#include "support/run_command.hpp"

namespace rtmor::test {

// Compiles dir/driver.cpp into dir/driver with the contract's flags; the command's result.
inline CommandResult build_driver(const std::filesystem::path& dir) {
  const std::string d = "'" + dir.string() + "'";
  return run_command(
      fmt::format("'{}' -std=c++17 -O2 -Wall -Wextra -Wpedantic -Wconversion -Wshadow "
                  "-Wsign-conversion -Werror -fno-exceptions -fno-rtti -o {}/driver {}/driver.cpp",
                  RTMOR_TEST_CXX, d, d));
}

struct GeneratedRun {
  bool built = false;
  std::string build_log;
  long probe_allocations = -1;  // allocations the driver makes on purpose (must be >= 2)
  long step_allocations = -1;   // allocations during reset() and the step() loop (must be 0)
  Matrix outputs;               // p x steps
};

// `header` is the generated file in `dir`; `qualified` the class with its namespace.
inline GeneratedRun build_and_run(const std::filesystem::path& dir, const std::string& header,
                                  const std::string& qualified, const Matrix& inputs) {
  const std::string driver = fmt::format(R"(#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "{0}"

static long g_allocations = 0;
extern "C" void* __libc_malloc(std::size_t size) noexcept;
extern "C" void __libc_free(void* p) noexcept;
extern "C" void* malloc(std::size_t size) noexcept {{
  ++g_allocations;
  return __libc_malloc(size);
}}
void* operator new(std::size_t size) {{
  ++g_allocations;
  void* p = __libc_malloc(size ? size : 1);
  if (!p) std::abort();
  return p;
}}
void* operator new[](std::size_t size) {{ return operator new(size); }}
void operator delete(void* p) noexcept {{ __libc_free(p); }}
void operator delete[](void* p) noexcept {{ __libc_free(p); }}
void operator delete(void* p, std::size_t) noexcept {{ __libc_free(p); }}
void operator delete[](void* p, std::size_t) noexcept {{ __libc_free(p); }}

using Model = {1};
constexpr long kMaxValues = 1L << 22;
static double g_inputs[kMaxValues];
static double g_outputs[kMaxValues];

int main() {{
  const long before = g_allocations;
  int* probe = new int(1);
  void* raw = std::malloc(16);
  const long probe_count = g_allocations - before;
  delete probe;
  std::free(raw);

  std::FILE* in = std::fopen("inputs.txt", "r");
  long steps = 0;
  if (!in || std::fscanf(in, "%ld", &steps) != 1) return 2;
  if (steps * Model::kInputs > kMaxValues || steps * Model::kOutputs > kMaxValues) return 2;
  for (long i = 0; i < steps * Model::kInputs; ++i)
    if (std::fscanf(in, "%lf", &g_inputs[i]) != 1) return 2;
  std::fclose(in);

  Model model;
  Model::Scalar u[Model::kInputs], y[Model::kOutputs];
  const long start = g_allocations;
  model.reset();
  for (long k = 0; k < steps; ++k) {{
    for (int j = 0; j < Model::kInputs; ++j)
      u[j] = static_cast<Model::Scalar>(g_inputs[k * Model::kInputs + j]);
    model.step(u, y);
    for (int i = 0; i < Model::kOutputs; ++i) g_outputs[k * Model::kOutputs + i] = y[i];
  }}
  const long during = g_allocations - start;
  std::printf("%ld %ld %ld\n", probe_count, during, steps);
  for (long i = 0; i < steps * Model::kOutputs; ++i) std::printf("%.17g\n", g_outputs[i]);
  return 0;
}}
)",
                                         header, qualified);
  std::ofstream(dir / "driver.cpp") << driver;
  {
    std::ofstream file(dir / "inputs.txt");
    file << inputs.cols() << "\n";
    for (Index k = 0; k < inputs.cols(); ++k) {
      for (Index j = 0; j < inputs.rows(); ++j)
        file << fmt::format("{:.17g}\n", inputs(j, k));
    }
  }
  GeneratedRun run;
  const std::string d = "'" + dir.string() + "'";
  const auto build = build_driver(dir);
  run.build_log = build.out + build.err;
  run.built = build.exit_code == 0;
  if (!run.built)
    return run;
  const auto result = run_command("cd " + d + " && ./driver");
  if (result.exit_code != 0)
    return run;
  std::istringstream out(result.out);
  long steps = 0;
  out >> run.probe_allocations >> run.step_allocations >> steps;
  std::vector<double> values;
  for (double v; out >> v;)
    values.push_back(v);
  const Index outputs = steps > 0 ? static_cast<Index>(values.size()) / steps : 0;
  run.outputs = Matrix(outputs, steps);
  for (Index k = 0; k < steps; ++k) {
    for (Index i = 0; i < outputs; ++i)
      run.outputs(i, k) = values[static_cast<std::size_t>(k * outputs + i)];
  }
  return run;
}

}  // namespace rtmor::test
