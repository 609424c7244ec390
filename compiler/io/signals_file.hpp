// signals.yaml: the names, units and sample time that go with a MatrixMarket model folder.
//
//   inputs:  [strut_force]        # one name per input (column of B and D)
//   outputs: [strut_disp]         # one name per output (row of C and D)
//   states:  [x_tub, v_tub]       # optional
//   sample_time: 0                # seconds; 0 or absent: continuous time
//
// A signal's unit (model/physical_units.hpp: `N`, `mm`, `deg/s`, `N*m`, `1`) is given in its
// entry, which is then a mapping with the keys `name` and `unit`:
//
//   inputs:  [{name: strut_force, unit: N}]
//   outputs: [{name: strut_disp, unit: mm}, {name: tilt, unit: deg}, plain_name]
//
// or, for a whole list at once, as a parallel list (`~` for a signal whose unit is unknown):
//
//   outputs: [strut_disp, tilt]
//   output_units: [mm, deg]
//
// One kind of signal uses one of the two forms. A signal without a unit has an unknown one. The
// mapping form is what rtmor writes.
#pragma once

#include <string>
#include <vector>

#include "model/signal_units.hpp"

namespace rtmor {

struct SignalsFile {
  std::vector<std::string> inputs, outputs, states;
  // One per input (output) when any is given, else empty; origin "signals.yaml:line:col".
  std::vector<SignalUnit> input_units, output_units;
  double sample_time = 0.0;
};

// Parses the YAML text; unknown keys and wrong types are InputErrors with file and line.
SignalsFile parse_signals_file(const std::string& text, const std::string& file);

std::string format_signals_file(const SignalsFile& signals);

}  // namespace rtmor
