// What one Adams or MotionSolve file contributes to a model: some of the matrices A, B, C, D,
// some signal names, maybe units. A bundle (io/bundle.hpp) merges several of these.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "io/adams_variable_dimensions.hpp"
#include "io/diagnostics.hpp"
#include "io/plant_elements.hpp"
#include "model/state_space.hpp"

namespace rtmor {

// Units as an Adams `UNITS/` statement (FORCE=NEWTON, LENGTH=MILLIMETER, ...) or an Adams View
// `defaults units` command (length = mm, time = sec, angle = deg, ...) writes them. The angle
// unit is View's, for the values it reads and shows; the solver's functions measure angles in
// radians whatever it is (docs/formats.md, "Units"), so it is reported, never applied.
struct AdamsUnits {
  std::string force, mass, length, time, angle;
  std::string origin;  // the statement that gave them: "adm UNITS", "cmd defaults units"
  SourceLocation where;
};

struct SourceContent {
  std::string format;  // reader name: "controls-script", "matrixx-fsave", ...
  std::string file;
  // A, B, C, D in that order; an absent matrix stays nullopt (Adams omits B and D without plant
  // inputs, C and D without plant outputs: docs/formats.md, "Shape rules").
  std::array<std::optional<Matrix>, 4> matrices;
  std::array<SourceLocation, 4> matrix_locations;
  // Names as the source writes them; empty when the source has none.
  std::vector<std::string> input_names, output_names, state_names;
  // What each input and output measures, beside its name (empty when the source does not say:
  // only the `.adm` and `.cmd` readers work it out, io/adams_variable_dimensions.hpp).
  std::vector<SignalDimension> input_dimensions, output_dimensions;
  std::optional<AdamsUnits> units;
  std::optional<double> sample_time;
  // Controls script: the PINPUT / POUTPUT element names it was exported with.
  std::vector<std::string> pinput_elements, poutput_elements;
  // What the Adams commands that write the state matrices of a names-only export need
  // (io/statematrix_command.hpp): the Adams View model (`.cmd` `model create`, the `.adm` title
  // `Adams View model name: X`; empty when the file does not say) and the plant input / output
  // element the names were taken from (`.adm` PINPUT/POUTPUT with its adams_view_name, `.cmd`
  // plant input / output with its full name as written).
  std::string model_name;
  std::optional<PlantElement> pinput_used, poutput_used;

  bool has_matrices() const {
    for (const auto& m : matrices) {
      if (m)
        return true;
    }
    return false;
  }
};

// "A", "B", "C", "D" for 0..3.
const char* model_matrix_name(int index);

}  // namespace rtmor
