// Turning one Adams / MotionSolve export — a single file or a bundle of sibling files — into a
// validated StateSpace (docs/formats.md, "Bundles and names").
//
// A path that names a file is read with the reader its content calls for (io/format_detection).
// A numeric table holds one matrix, so its name must match one of the table patterns
// (ReaderOptions::table_patterns, `{base}.a` etc.), and the bundle of that base is read. A path
// that names no file is a bundle base: `{base}.a/.b/.c/.d` (per the patterns), `{base}.mat`,
// `{base}.m`, `{base}.adm`, `{base}.cmd`, `{base}.xml`. Matrices come from one source only (two
// sources holding matrices is an error naming both); names come, per kind, from the first source
// that has them: the matrix file itself, then the Controls script (`ADAMS_inputs`/`ADAMS_outputs`),
// then the .adm (PINPUT/POUTPUT VARIABLE names, PSTATE), then the Adams View .cmd (the plant
// elements' variable names), then the MotionSolve .xml (Reference_Variable labels), then the
// defaults u1.., y1.., x1... A file given alone also takes names from its siblings `{stem}.m`,
// `{stem}.adm` and `{stem}.cmd` when it has none.
//
// Matrices the export leaves out ("Shape rules": no plant input means no B and D, no plant output
// no C and D) are reported as absent: an absent B (C) is only accepted when there are no inputs
// (outputs); an absent D with B and C present is taken as zero with a warning. An empty table takes
// its other dimension from the rest of the set. Then: names checked against the dimensions, model
// validation (model/state_space.hpp: shapes, finiteness with the element named), warnings above
// 5000 states or for |value| > 1e12, and units (model/unit_scaling.hpp): the model's time, length
// and force units are the user's options (a unit the options leave out is taken from the files;
// the files' units are named in a warning), else the units the matrix file states (an ADAMSMAT2
// header), else the .adm UNITS statement, else the .cmd `defaults units`, else s, m, N — their
// source is recorded in model.units.source. Each input and output whose dimension the .adm (else
// the .cmd) states gets its unit in those units (angles in radians, or degrees under RTOD) and is
// converted to SI by it; the others keep their values, each named in a warning when the model's
// units are not SI. Sources that hold names only are refused with the Adams commands that write
// the matrices (io/statematrix_command.hpp).
#pragma once

#include <filesystem>
#include <vector>

#include "io/diagnostics.hpp"
#include "io/reader_options.hpp"
#include "model/state_space.hpp"
#include "model/unit_scaling.hpp"

namespace rtmor {

// True when `path` is a file one of the Adams readers takes, or the base of a bundle.
bool is_adams_model(const std::filesystem::path& path, const ReaderOptions& options);

// The files read_adams_model reads for `path`, in its order: the tables {base}.a/.b/.c/.d (by
// the patterns), the file given, its siblings {base}.mat/.m/.adm/.cmd/.xml that exist. For the
// build's dependencies (`rtmor compile --list-outputs`); the same InputErrors as the reader for
// a path that is no export.
std::vector<std::filesystem::path> adams_model_files(const std::filesystem::path& path,
                                                     const ReaderOptions& options);

StateSpace read_adams_model(const std::filesystem::path& path, const ReaderOptions& options,
                            const UnitOptions& units, Diagnostics* diagnostics);

}  // namespace rtmor
