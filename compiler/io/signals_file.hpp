// signals.yaml: the names and sample time that go with a MatrixMarket model folder.
//
//   inputs:  [strut_force]        # one name per input (column of B and D)
//   outputs: [strut_disp]         # one name per output (row of C and D)
//   states:  [x_tub, v_tub]       # optional
//   sample_time: 0                # seconds; 0 or absent: continuous time
#pragma once

#include <string>
#include <vector>

namespace rtmor {

struct SignalsFile {
  std::vector<std::string> inputs, outputs, states;
  double sample_time = 0.0;
};

// Parses the YAML text; unknown keys and wrong types are InputErrors with file and line.
SignalsFile parse_signals_file(const std::string& text, const std::string& file);

std::string format_signals_file(const SignalsFile& signals);

}  // namespace rtmor
