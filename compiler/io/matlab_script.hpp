// The MATLAB assignment-script subset (docs/formats.md, "MATLAB assignment script"): what a
// MotionSolve "Matlab format" export, an Adams Controls linear export or a hand-made file may hold.
// It is read, never evaluated.
//
// Statements: `NAME = [ ... ]`, `NAME = scalar`, `NAME = 'text'` (or "text"),
// `NAME = { 'a'; 'b' }`, `NAME = zeros(p,m)`, `NAME = eye(n)`, ended by `;`, `,` or a newline.
// Inside `[ ]` a newline or `;` ends a row, blanks or `,` separate columns, empty rows are
// ignored, `...` continues the line (the rest of that line is a comment), `%` starts a comment
// outside strings, and `%{` / `%}` alone on their lines enclose a (nestable) block comment.
// Sign rule: a `+`/`-` after a blank and directly before a digit or `.` starts a new element
// (`[1 -2]` is two elements); with blanks on both sides it is MATLAB's binary minus (`[1 - 2]`
// is -1), which is refused as an unsupported expression rather than evaluated. Strings have no
// backslash escapes (Windows paths end in `\'`); `''` is a quote. Numbers follow
// io/number_token.hpp (E and D exponents); Inf and NaN are read as numbers and refused there, at
// their line and column (a model holds finite numbers only).
//
// Strict mode (a MATLAB script model) refuses any other statement. Tolerant mode (the Controls
// script, docs/formats.md "Controls plant script") skips other statements — `if`, `global`, calls,
// `x = strcat(...)` — knowing where strings and comments are, so that `'%%% Error'` or `'C:\dir\'`
// do not derail it.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "io/diagnostics.hpp"
#include "io/reader_options.hpp"
#include "io/source_content.hpp"
#include "model/state_space.hpp"

namespace rtmor {

struct MatlabAssignment {
  enum class Kind { kMatrix, kString, kStrings };
  std::string name;
  Kind kind = Kind::kMatrix;
  Matrix matrix;                     // kMatrix (a scalar is 1x1)
  std::string text;                  // kString
  std::vector<std::string> strings;  // kStrings (a cell array of strings)
  SourceLocation where;              // of the name
};

enum class MatlabMode { kStrict, kTolerant };

// All supported assignments in file order. In tolerant mode a value that fails to parse is
// skipped with a warning unless `must_parse(name)` is true, in which case the error is thrown.
std::vector<MatlabAssignment> parse_matlab_assignments(
    std::string_view text, const std::string& file, MatlabMode mode,
    const std::function<bool(const std::string&)>& must_parse, Diagnostics* diagnostics,
    long long max_elements = ReaderOptions{}.max_matrix_elements);

// A MATLAB script model: A, B, C, D under the names of ReaderOptions (case-insensitive), names
// from the cell arrays `input_names`, `output_names`, `state_names`, and `sample_time`.
SourceContent read_matlab_script(std::string_view text, const std::string& file,
                                 const ReaderOptions& options, Diagnostics* diagnostics);

// The model as such a script: each matrix as `A = [ ... ];`, one row per line, with 17
// significant digits (every double round-trips exactly, in rtmor and in Octave/MATLAB); empty
// matrices as `zeros(r, c)`; names as cell arrays. read_matlab_script reads it back exactly.
std::string format_matlab_script(const StateSpace& model);

}  // namespace rtmor
