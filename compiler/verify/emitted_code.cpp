#include "verify/emitted_code.hpp"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>

#include "io/number_token.hpp"
#include "support/file_io.hpp"
#include "support/scratch_folder.hpp"

namespace rtmor {
namespace {

// `text` as one single-quoted shell word.
std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs `command` through /bin/sh; returns its exit status (-1 when it did not exit normally).
int run_shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The driver: reads the signals from inputs.txt (count, then per signal its sample count and
// the samples row by row), and prints per signal its sample count and then y row by row. It
// stays within the contract's flags (-Werror with -Wconversion and -Wsign-conversion) so that
// any warning comes from the header.
std::string driver_source(const std::string& header_name, const std::string& qualified_class) {
  return fmt::format(R"(#include <cstdio>

#include "{0}"

using Model = {1};

int main() {{
  std::FILE* in = std::fopen("inputs.txt", "r");
  if (in == nullptr) return 2;
  long signals = 0;
  if (std::fscanf(in, "%ld", &signals) != 1) return 2;
  static Model model;  // static: the state of a large model stays off the stack
  for (long s = 0; s < signals; ++s) {{
    long steps = 0;
    if (std::fscanf(in, "%ld", &steps) != 1) return 2;
    std::printf("%ld\n", steps);
    model.reset();
    Model::Scalar u[Model::kInputs];
    Model::Scalar y[Model::kOutputs];
    for (long k = 0; k < steps; ++k) {{
      for (int j = 0; j < Model::kInputs; ++j) {{
        double value = 0.0;
        if (std::fscanf(in, "%lf", &value) != 1) return 2;
        u[j] = static_cast<Model::Scalar>(value);
      }}
      model.step(u, y);
      for (int i = 0; i < Model::kOutputs; ++i)
        std::printf("%.17g\n", static_cast<double>(y[i]));
    }}
  }}
  std::fclose(in);
  return 0;
}}
)",
                     header_name, qualified_class);
}

}  // namespace

std::optional<std::string> find_system_compiler() {
  if (const char* cxx = std::getenv("CXX"); cxx != nullptr && *cxx != '\0')
    return std::string(cxx);
  const char* path = std::getenv("PATH");
  std::istringstream folders(path != nullptr ? path : "");
  for (std::string folder; std::getline(folders, folder, ':');) {
    const std::filesystem::path candidate =
        std::filesystem::path(folder.empty() ? "." : folder) / "c++";
    if (::access(candidate.c_str(), X_OK) == 0)
      return std::string("c++");
  }
  return std::nullopt;
}

EmittedRun run_emitted_code(const std::string& compiler, const std::string& header_name,
                            const std::string& header_bytes, const std::string& qualified_class,
                            Index inputs, Index outputs,
                            const std::vector<SampledSignal>& signals) {
  EmittedRun run;
  const ScratchFolder scratch("compare");
  const auto& dir = scratch.path();
  scratch.write(header_name, header_bytes);
  scratch.write("driver.cpp", driver_source(header_name, qualified_class));
  {
    std::string text = fmt::format("{}\n", signals.size());
    for (const auto& signal : signals) {
      text += fmt::format("{}\n", signal.samples());
      for (Index k = 0; k < signal.samples(); ++k) {
        for (Index j = 0; j < inputs; ++j)
          text += fmt::format("{:.17g}\n", signal.values(k, j));
      }
    }
    scratch.write("inputs.txt", text);
  }

  const std::string d = shell_quoted(dir.string());
  const int built = run_shell(fmt::format(
      "{} -std=c++17 -O2 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wsign-conversion "
      "-Werror -fno-exceptions -fno-rtti -o {}/driver {}/driver.cpp >{}/build.log 2>&1",
      compiler, d, d, d));
  if (built != 0) {
    run.log = fmt::format("`{}` could not compile {} (exit {}):\n{}", compiler, header_name, built,
                          read_file_bytes(dir / "build.log"));
    return run;
  }
  const int ran = run_shell(fmt::format("cd {} && ./driver >outputs.txt 2>run.log", d));
  if (ran != 0) {
    run.log = fmt::format("the compiled {} driver failed (exit {}): {}", header_name, ran,
                          read_file_bytes(dir / "run.log"));
    return run;
  }

  // Read back: per signal its sample count, then N x p numbers.
  std::istringstream text(read_file_bytes(dir / "outputs.txt"));
  const auto next = [&]() -> std::optional<double> {
    std::string token;
    if (!(text >> token))
      return std::nullopt;
    if (const auto value = parse_real_token(token))
      return value;
    // printf's spellings of a diverged output: kept as values so that the metric fails.
    if (token.find("nan") != std::string::npos)
      return std::numeric_limits<double>::quiet_NaN();
    if (token.find("inf") != std::string::npos)
      return token[0] == '-' ? -std::numeric_limits<double>::infinity()
                             : std::numeric_limits<double>::infinity();
    return std::nullopt;
  };
  for (const auto& signal : signals) {
    const auto steps = next();
    if (!steps || *steps != static_cast<double>(signal.samples())) {
      run.log =
          fmt::format("the compiled {} driver printed an unexpected sample count", header_name);
      return run;
    }
    Matrix y(signal.samples(), outputs);
    for (Index k = 0; k < y.rows(); ++k) {
      for (Index i = 0; i < outputs; ++i) {
        const auto value = next();
        if (!value) {
          run.log = fmt::format("the compiled {} driver printed fewer outputs than expected",
                                header_name);
          return run;
        }
        y(k, i) = *value;
      }
    }
    run.outputs.push_back(std::move(y));
  }
  run.ok = true;
  return run;
}

}  // namespace rtmor
