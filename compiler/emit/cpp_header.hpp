// The generated C++17 header of a realized discrete model (design.md, "The generated code
// contract").
//
// One self-contained header, no includes, holding one class in the configured namespace:
//
//   class Name {
//    public:
//     using Scalar = float | double;
//     static constexpr int kStates, kInputs, kOutputs;
//     static constexpr double kSamplePeriod;                       // seconds
//     static constexpr const char* kInputNames[kInputs], kOutputNames[kOutputs];
//     struct Input  { static constexpr int <identifier> = index; ... };
//     struct Output { static constexpr int <identifier> = index; ... };
//     void reset() noexcept;                                       // x = 0
//     void output(const Scalar* u, Scalar* y) const noexcept;     // y = C x + D u
//     void update(const Scalar* u) noexcept;                       // x = A x + B u
//     void step(const Scalar* u, Scalar* y) noexcept;              // output, then update
//     const Scalar* state() const noexcept;
//    private:
//     static constexpr Scalar kA[], kB[], kC[], kD[];              // coefficients
//     Scalar x_[kStates];
//   };
//
// No heap, exceptions, virtual calls, I/O or static objects with constructors. The arithmetic
// is the one realize/simulate.hpp describes: every sum starts at 0 and runs over the nonzero
// coefficients of a row in ascending column order, first the state part, then the input part.
// Structure is exploited per form: dense loops over full row-major arrays; modal is unrolled
// block by block in increment form x + (A - I) x (a 1×1 block stores λ - 1, a 2×2 block σ - 1
// and ω: two multiply-adds and one add per state; realize/simulate.hpp says why);
// schur runs each row from its first nonzero (the subdiagonal of a 2×2 block, else the
// diagonal). A D of zeros is left out entirely.
//
// Output is deterministic: no timestamp, no absolute path, literals from emit/number_format.hpp.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "realize/precision.hpp"
#include "realize/realization.hpp"

namespace rtmor {

struct EmitOptions {
  std::string name = "Model";  // class name and file stem; a C++ identifier
  std::string name_space;      // e.g. "rig::washer"; empty for the global namespace
  ScalarType scalar = ScalarType::kDouble;
};

// What the provenance comment says about where the model came from and what shaped it.
struct HeaderProvenance {
  std::string source_name;  // file or folder name of the model, never a path
  std::string source_sha256;
  std::vector<std::pair<std::string, std::string>> options;  // every option, in spec order
  std::optional<Vector> hsv;                                 // when reduced
  std::optional<double> error_bound;
  std::string reduction_notes;
  std::string precision_report;  // PrecisionReport::text("")
};

// The header text. The realization must be discrete with at least one input and one output.
std::string emit_cpp_header(const Realization& realization, const EmitOptions& options,
                            const HeaderProvenance& provenance);

}  // namespace rtmor
