// Adams dataset `.adm` (docs/formats.md, "Adams datasets and View commands"), read for names,
// ids and units only — not a full ADM parser. Confirmed from a real export in a public project.
//
// Line 1 is a title. Statements are `KEYWORD/id` followed by arguments; a continuation line
// starts with `,`; `!` starts a comment. The Adams View name of an element is in the comment
// just before it: `!  adams_view_name='Force_of_carry'`. From
//   VARIABLE/id            the name of each VARIABLE id,
//   PINPUT/id, VARIABLES = i1, i2, ...    the ordered input VARIABLE ids (B and D columns),
//   POUTPUT/id, VARIABLES = ...           the ordered output VARIABLE ids (C and D rows),
//   PSTATE/id, VARIABLES = ...            the state VARIABLE ids (state order [I]),
//   UNITS/ FORCE = ..., MASS = ..., LENGTH = ..., TIME = ...
// come the input, output and state names and the model's units. With several PINPUT (POUTPUT)
// statements the one to use is chosen by ReaderOptions::pinput_id (poutput_id) or by the element
// name a Controls script gives; otherwise it is an error listing them. What each input and
// output measures comes from the VARIABLE FUNCTIONs and from the SFORCE, VFORCE, VTORQUE and
// GFORCE statements that apply the inputs (io/adams_variable_dimensions.hpp); an argument's
// items are split at commas and backslashes outside parentheses. Numbers in other statements are
// not read, and numbers in functions are read by io/adams_function_dimension.hpp, where `90D`
// is 90 degrees (not a D exponent): they never reach the number grammar.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "io/diagnostics.hpp"
#include "io/reader_options.hpp"
#include "io/source_content.hpp"

namespace rtmor {

// True when the first line after the title that is neither blank nor a `!` comment is a
// `KEYWORD/` statement (docs/formats.md, "Format detection").
bool is_adm_dataset(std::string_view text);

// `pinput_elements` / `poutput_elements`: element names from a Controls script (may be empty).
SourceContent read_adm_dataset(std::string_view text, const std::string& file,
                               const ReaderOptions& options,
                               const std::vector<std::string>& pinput_elements,
                               const std::vector<std::string>& poutput_elements,
                               Diagnostics* diagnostics);

}  // namespace rtmor
