// Adams View command file `.cmd` (docs/formats.md, "Adams datasets and View commands"), read
// for the plant's signal names and the model's default units only — not a command-language
// interpreter. Confirmed from real Controls plant exports in public projects and the Adams
// command-language guide (`&` continuation, `!` comments).
//
// A command is a few command words followed by `parameter = value` pairs; a line ending in `&`
// continues on the next; a `!` starts a comment (at the start of a line, or after a blank outside
// quotes and parentheses: `if condition = (! db_exists(...))` negates, it does not comment);
// values are words, "quoted strings", (parenthesized expressions) or comma-separated lists. From
//   model create                     model_name = Load_Test
//   defaults units                   length = mm, time = sec, force = newton, mass = kg
//   data_element create variable     variable_name = .Load_Test.Torque_rear, adams_id = 1
//   data_element create plant input  plant_input_name = ..., adams_id = 1,
//                                    variable_name = .Load_Test.Torque_rear,
//                                    .Load_Test.Torque_front
//   data_element create plant output (the same with plant_output_name)
//   data_element create plant state  (the same with plant_state_name)
// come the input, output and state names, in the order the plant elements list them, and the
// units. A name is the element's full name without the leading `.model.`
// (`.Load_Test.Controls_Plant_1.x` -> `Controls_Plant_1.x`), which is the `adams_view_name` the
// `.adm` of the same model writes. Several plant inputs (outputs) are chosen as in the `.adm`
// (io/plant_elements.hpp: ReaderOptions::pinput_id, or the Controls script's element name).
// What each input and output measures comes from the variables' `function = "..."` (several
// quoted strings are one expression) and, for inputs, from the `force create direct
// single_component_force` (type_of_freedom translational or rotational), `force_vector`,
// `torque_vector` and `general_force` commands whose function parameters apply them
// (io/adams_variable_dimensions.hpp; VARVAL(.model.name) names a variable). The `defaults units`
// angle unit is kept for reports only (io/source_content.hpp says why).
// Command words and parameter names must be written in full (Adams View accepts abbreviations;
// exports never use them) and are matched in any case.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "io/diagnostics.hpp"
#include "io/reader_options.hpp"
#include "io/source_content.hpp"

namespace rtmor {

// True when the first line that is neither blank nor a `!` comment starts with one of the
// command words an exported `.cmd` begins with (`defaults`, `model`, `data_element`, `part`,
// `marker`, `variable`, `plugin`, `if`, `color`, `view`, `file`), followed by a blank or `&`.
bool is_adams_view_commands(std::string_view text);

// `pinput_elements` / `poutput_elements`: element names from a Controls script (may be empty).
SourceContent read_adams_view_commands(std::string_view text, const std::string& file,
                                       const ReaderOptions& options,
                                       const std::vector<std::string>& pinput_elements,
                                       const std::vector<std::string>& poutput_elements,
                                       Diagnostics* diagnostics);

}  // namespace rtmor
