// The refusal of a names-only export (io/statematrix_command.hpp): the Adams commands that write
// the missing matrices, filled in from the files at hand so that they can be copied.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/load_model.hpp"
#include "io/statematrix_command.hpp"
#include "support/temp_dir.hpp"

using namespace rtmor;
namespace fs = std::filesystem;

namespace {

// A non-linear Controls plant export as Adams 2020 writes it (names only; the element names
// without the model), and the dataset beside it.
const std::string kControls2020 =
    "% Adams / MATLAB Interface - Release 2020.0.0\n"
    "ADAMS_prefix = 'washer' ;\n"
    "ADAMS_inputs  = 'strut_force' ;\n"
    "ADAMS_outputs = 'tub_x!tub_z' ;\n"
    "ADAMS_pinput = 'Controls_Plant_1.ctrl_pinput' ;\n"
    "ADAMS_poutput = 'Controls_Plant_1.ctrl_poutput' ;\n"
    "ADAMS_uy_ids  = [\n 5\n 8\n 9\n ] ;\n"
    "ADAMS_mode   = 'non-linear' ;\n";
const std::string kDataset =
    "Adams View model name: washer\n"
    "!  adams_view_name='strut_force'\nVARIABLE/5, FUNCTION = 0\n"
    "!  adams_view_name='tub_x'\nVARIABLE/8, FUNCTION = DX(9,10)\n"
    "!  adams_view_name='tub_z'\nVARIABLE/9, FUNCTION = DZ(9,10)\n"
    "!  adams_view_name='Controls_Plant_1.ctrl_pinput'\nPINPUT/1, VARIABLES = 5\n"
    "!  adams_view_name='Controls_Plant_1.ctrl_poutput'\nPOUTPUT/2, VARIABLES = 8, 9\n";

std::string load_error(const fs::path& path) {
  try {
    load_model(path);
  } catch (const InputError& e) {
    return e.message();
  }
  return "no error";
}

}  // namespace

TEST_CASE("names-only export: the Adams View and Solver commands, filled in from .m and .adm") {
  test::TempDir dir;
  std::ofstream(dir / "washer.m", std::ios::binary) << kControls2020;
  std::ofstream(dir / "washer.adm", std::ios::binary) << kDataset;
  const std::string message = load_error(dir / "washer");
  INFO(message);
  // Before: "... hold names only (a non-linear Controls export or a dataset); expected A, B, C,
  // D from a MATRIXx, MATLAB, ADAMSMAT or table export", without saying how to get them.
  CHECK(message.find("no state matrices: " + (dir / "washer.m").string() + " (controls-script), " +
                     (dir / "washer.adm").string() +
                     " (adm-dataset) hold names only (a Controls plant export made with "
                     "ADAMS_mode = 'non-linear' holds no matrices); rtmor needs A, B, C, D") == 0);
  CHECK(message.find("\n  simulation single_run statematrix model_name=.washer "
                     "plant_input_name=.washer.Controls_Plant_1.ctrl_pinput "
                     "plant_output_name=.washer.Controls_Plant_1.ctrl_poutput "
                     "matrix_format=matlab file_name=washer_linear\n") != std::string::npos);
  CHECK(message.find("\n  LINEAR/STATEMAT, PINPUT=1, POUTPUT=2, FORMAT=MATLAB, "
                     "FILE=washer_linear\n") != std::string::npos);
  CHECK(message.find("(rtmor info washer_linear)") != std::string::npos);
  CHECK(message.find("<") == std::string::npos);  // nothing left to fill in
}

TEST_CASE("names-only export: what no file says stays a placeholder, and is named") {
  // The Controls script alone: the model and the ids are unknown.
  SourceContent controls;
  controls.file = "plant.m";
  controls.format = "controls-script";
  controls.pinput_elements = {"Controls_Plant_1.ctrl_pinput"};
  controls.poutput_elements = {".rig.Controls_Plant_1.ctrl_poutput"};  // a full name gives it
  const std::string message = names_only_message({&controls}, "plant");
  INFO(message);
  CHECK(message.find("model_name=.rig plant_input_name=.rig.Controls_Plant_1.ctrl_pinput "
                     "plant_output_name=.rig.Controls_Plant_1.ctrl_poutput") != std::string::npos);
  CHECK(message.find("LINEAR/STATEMAT, PINPUT=<PINPUT id>, POUTPUT=<POUTPUT id>, FORMAT=MATLAB, "
                     "FILE=plant_linear") != std::string::npos);
  CHECK(message.find("the files at hand do not say the PINPUT and POUTPUT ids (the .adm says "
                     "them): fill in yours") != std::string::npos);
  // A .cmd alone: its model and plant elements, written as full names.
  SourceContent commands;
  commands.file = "plant.cmd";
  commands.format = "adams-view-commands";
  commands.model_name = "Load_Test";
  commands.pinput_used = PlantElement{1, ".Load_Test.PINPUT_1", {}, 40};
  const std::string from_cmd = names_only_message({&commands}, "plant");
  INFO(from_cmd);
  CHECK(from_cmd.find("holds names only; rtmor needs") != std::string::npos);
  CHECK(from_cmd.find("model_name=.Load_Test plant_input_name=.Load_Test.PINPUT_1 "
                      "plant_output_name=<plant output>") != std::string::npos);
  CHECK(from_cmd.find("PINPUT=1, POUTPUT=<POUTPUT id>") != std::string::npos);
  CHECK(from_cmd.find("do not say the plant output (<plant output>), the PINPUT and POUTPUT ids") !=
        std::string::npos);
}
