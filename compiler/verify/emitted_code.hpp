// Model (d) of `rtmor compare`: the generated header itself, compiled with the system C++
// compiler and run on the comparison's input signals.
//
// Why: the discrete model (c) is what the header is meant to implement; compiling and running
// the emitted text proves that it builds with the generated-code contract's flags and that its
// coefficients, realization and scalar type reproduce (c) — errors no analysis of (c) can see
// (a literal printed wrongly, a float rounding beyond the precision analysis, a broken emitter).
//
// How: the header and a small driver are written to a fresh temporary folder, compiled with
//   <compiler> -std=c++17 -O2 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wsign-conversion
//              -Werror -fno-exceptions -fno-rtti
// (the flags the header promises to be clean under: docs/design.md, "The generated code contract"),
// and run once for all signals: for each it calls reset() and then step(u, y) per sample, printing
// y with 17 significant digits, which reads back into the same double. The folder
// (support/scratch_folder.hpp) is removed afterwards, also on an exception or a SIGINT/SIGTERM.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/state_space.hpp"
#include "verify/test_signals.hpp"

namespace rtmor {

// The system C++ compiler: the command in $CXX when it is set and not empty (it may carry
// arguments, e.g. "ccache g++"), else `c++` when it is on PATH; nothing when neither exists.
std::optional<std::string> find_system_compiler();

struct EmittedRun {
  bool ok = false;              // built and ran; otherwise `log` says why
  std::string log;              // compiler or driver messages when !ok
  std::vector<Matrix> outputs;  // per signal, N x p (as simulate_discrete returns them)
};

// Compiles the header `header_name` with content `header_bytes`, defining `qualified_class`
// (namespace::Name) with `inputs` inputs and `outputs` outputs, and runs it on every signal.
EmittedRun run_emitted_code(const std::string& compiler, const std::string& header_name,
                            const std::string& header_bytes, const std::string& qualified_class,
                            Index inputs, Index outputs, const std::vector<SampledSignal>& signals);

}  // namespace rtmor
