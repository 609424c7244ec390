// The generated C++17 header of a realized discrete model (docs/design.md, "The generated
// code contract").
//
// One self-contained header, no includes, holding one class in the configured namespace:
//
//   class Name {
//    public:
//     using Scalar = float | double;
//     static constexpr int kStates, kInputs, kOutputs;
//     static constexpr double kSamplePeriod;                       // seconds
//     static constexpr const char* kInputNames[kInputs], kOutputNames[kOutputs];
//     struct Input  { static constexpr int <identifier> = index; ... };  // emit/
//     struct Output { static constexpr int <identifier> = index; ... };  // generated_identifiers
//                                          (each index with a comment: its signal's unit)
//     static constexpr const char* kInputUnits[kInputs], kOutputUnits[kOutputs];  // "unknown"
//     void reset() noexcept;                                       // x = 0
//     void reset(const Scalar* x0) noexcept;                       // x = x0
//     void set_state(const Scalar* x) noexcept;                    // x = x (e.g. from state())
//     void settle(const Scalar* u) noexcept;   // x = (I - A)^-1 B u, the steady state for a
//                                              // constant u (only when 1 is not a pole of A)
//     void output(const Scalar* u, Scalar* y) const noexcept;     // y = C x + D u
//     void update(const Scalar* u) noexcept;                       // x = A x + B u
//     void step(const Scalar* u, Scalar* y) noexcept;              // output, then update
//     const Scalar* state() const noexcept;
//    private:
//     static constexpr Scalar kA[], kB[], kC[], kD[];              // coefficients (modal:
//     static constexpr Scalar kSettle[];                           // kSigma, kOmega, kLambda
//     Scalar x_[kStates];                                          // instead of kA)
//   };
//
// No heap, exceptions, virtual calls, I/O or static objects with constructors. The arithmetic
// is the one realize/simulate.hpp describes, operation for operation: each output as four
// partial sums over the states, combined pairwise, then the D terms; each state update a sum
// over A's row in ascending column order, then the input terms. The loops multiply every stored
// coefficient, zeros included (realize/simulate.hpp skips the zeros, which changes no value).
// Structure is exploited per form: dense loops over full column-major arrays; modal runs in the
// split layout of realize/realization.hpp, one vectorizable loop over the complex pairs and one
// over the real poles, in increment form x + ((A - I) x + B u) (σ - 1 and ω per pair, λ - 1 per
// real pole: two multiply-adds and two adds per state; realize/simulate.hpp says why); schur
// runs each column down to its last nonzero row. A D of zeros is left out entirely.
//
// The comments say what the model is: each signal's unit, the kept modes of the reduced
// continuous model (emit/kept_modes.hpp), the reduction's method and a-priori bound, and what
// step() returns and when. settle()'s matrix is computed here (emit/steady_state.hpp); when
// I - A is singular (a kept rigid-body mode) settle() is left out and the header says why.
//
// Output is deterministic: no timestamp, no absolute path, literals from emit/number_format.hpp.
// The user's text reaches the header only as string literals (number_format.hpp) and comment
// text (comment_text.hpp), and identifiers only as emit/generated_identifiers.hpp derives them,
// so that every header compiles; the provenance comment lists the signals whose identifier is
// not their name.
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
  // What error_bound sums, as the header's comment says it (hna's differs from BT's).
  std::string error_bound_rule = "2 x sum of the dropped HSVs";
  std::string reduction_method;  // "bfsr", ... (reduce/reduction_options.hpp), when reduced
  Index kept_stable = 0;         // σ kept, when reduced
  Index kept_unstable = 0;       // marginal and unstable states kept exactly, when reduced
  // A of the model before discretization (the reduced one, when reduced), for the list of kept
  // modes; none when the model was given discrete.
  std::optional<Matrix> continuous_A;
  std::string reduction_notes;
  std::string precision_report;  // PrecisionReport::text("")
};

// The header text. The realization must be discrete with at least one input and one output.
std::string emit_cpp_header(const Realization& realization, const EmitOptions& options,
                            const HeaderProvenance& provenance);

}  // namespace rtmor
