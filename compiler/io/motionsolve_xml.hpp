// MotionSolve XML model (`.xml`), read for the plant's input and output names only
// (docs/formats.md, "MotionSolve XML"): the order of Control_PlantInput / Control_PlantOutput's
// variable_id_list, with the labels of the variables it lists. The element layouts are from
// Altair's MotionSolve XML format reference (Param_Linear, Control_PlantInput,
// Control_PlantOutput) [C]; no real MotionSolve file was available to check them against.
//
// From the elements
//   <Reference_Variable id="301" label="strut_force" type="EXPRESSION" expr="..."/>
//   <Control_PlantInput id="1" num_element="2" variable_id_list="301, 302" label="..."/>
//   <Control_PlantOutput id="2" num_element="1" variable_id_list="401"/>
//   <Param_Linear ... pinput_id="1" poutput_id="2"/>
// the input (output) names are the labels of the Reference_Variables that the plant input
// (output) lists, in list order, which is the column order of B (row order of C). With several
// plant inputs the one used is ReaderOptions::pinput_id, else the one Param_Linear names, else
// it is an error listing them (io/plant_elements.hpp). `num_element` (also spelled
// `num_variable` in Altair's own examples) must equal the list length when given. A variable
// without a label is named VARIABLE_<id>, with a warning.
//
// XML itself is parsed by Expat (Debian libexpat1-dev): well-formedness, entities (`&amp;`),
// comments, CDATA and the character set are its job, and a malformed file is refused with
// Expat's message at its line and column. External entities are never loaded.
#pragma once

#include <string>
#include <string_view>

#include "io/diagnostics.hpp"
#include "io/reader_options.hpp"
#include "io/source_content.hpp"

namespace rtmor {

// True when the first character that is not white space is '<' (no other format rtmor reads
// starts that way).
bool is_xml_document(std::string_view text);

SourceContent read_motionsolve_xml(std::string_view text, const std::string& file,
                                   const ReaderOptions& options, Diagnostics* diagnostics);

}  // namespace rtmor
