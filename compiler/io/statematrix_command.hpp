// What to tell a user whose export holds signal names but no state matrices, and how Adams
// writes them.
//
// A Controls plant export made with `ADAMS_mode = 'non-linear'` (every real one seen) holds the
// names of the plant's inputs and outputs but no A, B, C, D, and so do the `.adm` and `.cmd` of
// the same plant. Adams writes the matrices for that plant by linearizing it at an operating
// point: in Adams View with the command (syntax as a real exported `.cmd` uses it)
//
//   simulation single_run statematrix model_name=.MODEL plant_input_name=.MODEL.PINPUT
//     plant_output_name=.MODEL.POUTPUT matrix_format=matlab file_name=NAME
//
// (`matrix_format=matrix_x`, the default, writes MATRIXx FSAVE instead; rtmor reads both), or in
// an Adams Solver command file with `LINEAR/STATEMAT, PINPUT=id, POUTPUT=id, FORMAT=MATLAB,
// FILE=NAME`. The message fills in what the files at hand say: the model (`.cmd` model create,
// `.adm` title, or the first part of a full element name), the plant input and output elements
// (the Controls script's ADAMS_pinput / ADAMS_poutput, else the `.adm` PINPUT / POUTPUT or the
// `.cmd` plant input / output that gave the names) and their ids, so that the command can be
// copied; what no file says is left as a placeholder in angle brackets and named.
#pragma once

#include <string>
#include <vector>

#include "io/source_content.hpp"

namespace rtmor {

// The error message for `sources` (all without matrices), suggesting `output_stem` + "_linear"
// as the file Adams is to write: "no state matrices: plant.m (controls-script) holds names only
// ...", then the Adams View command and the Solver command, one per line.
std::string names_only_message(const std::vector<const SourceContent*>& sources,
                               const std::string& output_stem);

}  // namespace rtmor
