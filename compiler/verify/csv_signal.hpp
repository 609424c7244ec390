// A recorded input (for example a rig log) read from CSV text.
//
//   time,strut_force            header: the time column, then one column per model input
//   0.0000,0.0                  one row per sample, times uniformly spaced and increasing
//   0.0005,1.25
//
// The time column is called `time` or `t` and comes first; the other columns are the model's
// input names in any order, each exactly once. Fields are separated by commas and may be
// surrounded by blanks; lines that are empty or start with `#` are skipped; CRLF line ends are
// accepted. Numbers are read locale-independently (io/number_token.hpp).
//
// The samples must be uniformly spaced (|t_k - t_0 - k·dt| <= 1e-6·dt with dt from the first
// two rows) and start at t_0 = 0, because exact responses use one fixed step. The signal holds
// first-order (piecewise linear) between samples, which is how a sampled physical signal is
// best reconstructed without knowing more about it.
//
// Every problem is an InputError at `file:line:column` (1-based, the column where the bad field
// starts) saying what was found and what was expected.
#pragma once

#include <string>
#include <vector>

#include "verify/test_signals.hpp"

namespace rtmor {

SampledSignal parse_csv_signal(const std::string& text, const std::string& file,
                               const std::vector<std::string>& input_names);

}  // namespace rtmor
