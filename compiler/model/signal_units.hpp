// The unit of each input and output of a model, kept beside its name (model/state_space.hpp:
// input_units, output_units), so that every stage, report and generated header can say what a
// signal measures and in which unit.
//
// A unit is known when the export says what the signal measures (an Adams VARIABLE's
// FUNCTION, the force element an input drives, a `unit:` in signals.yaml) and unknown
// otherwise; rtmor never guesses one. After loading, every known unit is the SI unit of its
// dimension (model/unit_scaling.hpp), so a model in memory measures lengths in m, forces in N,
// angles in rad.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "model/physical_units.hpp"

namespace rtmor {

struct SignalUnit {
  std::string unit;    // in the grammar of model/physical_units.hpp; empty: unknown
  std::string origin;  // how it is known ("VARIABLE/8 FUNCTION = DX(9, 10)", "signals.yaml"),
                       // or, when unknown, why not ("FUNCTION = STEP(...) uses STEP")
  bool known() const { return !unit.empty(); }
};

// Unit `index` of a model's list; an empty list stands for signals that are all unknown (a model
// built by a program that says nothing about units).
SignalUnit signal_unit(const std::vector<SignalUnit>& units, std::size_t index);

// The list for `count` signals: `units` itself, or `count` unknown units when it is empty.
std::vector<SignalUnit> signal_units_or_unknown(const std::vector<SignalUnit>& units,
                                                std::size_t count);

// True when at least one unit of the list is known.
bool any_known(const std::vector<SignalUnit>& units);

// "N (force)", "deg/s (angular rate)", "unknown".
std::string unit_label(const SignalUnit& unit);

// The dimension name of a known unit ("force"), empty when unknown.
std::string dimension_of(const SignalUnit& unit);

}  // namespace rtmor
