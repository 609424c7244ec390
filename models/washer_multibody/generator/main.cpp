// rtmor-washer-model: writes the linearized front-loader of washer_multibody_model.hpp in the
// layouts an Adams export uses (docs/formats.md):
//   BASE.m              Adams/Controls plant script: input and output names, VARIABLE ids
//   BASE.a .b .c .d     numeric tables, one matrix per file (CRLF, 17 significant digits)
//   BASE.mat            with --fsave: MATRIXx FSAVE ASCII, format (1P3E25.17), column-major
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <fstream>
#include <string>

#include "washer_multibody_model.hpp"

namespace {

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out)
    throw std::runtime_error("cannot write " + path);
}

std::string table(const Eigen::MatrixXd& m) {
  std::string out;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      out += fmt::format("{}{:.16E}", j == 0 ? "" : "  ", m(i, j));
    }
    out += "\r\n";
  }
  return out;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i ? "!" : "") + names[i];
  return out;
}

// The confirmed Controls plant-script layout (docs/formats.md, "Controls plant script"): names
// joined by '!', ids of the input VARIABLEs then of the output VARIABLEs.
std::string controls_script(const std::string& prefix, const washer::StateSpaceModel& model) {
  std::string s;
  s += "% Adams / MATLAB Interface - Release 2020.0.0\r\n";
  s += "global ADAMS_sysdir; % used by setup_rtw_for_adams.m\r\n";
  s += "global ADAMS_host; % used by start_adams_daemon.m\r\n";
  s += "machine=computer;\r\n";
  s += "datestr(now)\r\n";
  s += "ADAMS_exec = '' ;\r\n";
  s += "ADAMS_host = 'RIG-PC' ;\r\n";
  s += fmt::format("ADAMS_cwd ='C:\\Users\\rig\\Washer Projects\\{}\\'  ;\r\n", prefix);
  s += fmt::format("ADAMS_prefix = '{}' ;\r\n", prefix);
  s += "ADAMS_static = 'no' ;\r\n";
  s += "ADAMS_solver_type = 'C++' ;\r\n";
  s += "ADAMS_version = '2020' ;\r\n";
  s += "ADAMS_init = '' ;\r\n";
  s += fmt::format("ADAMS_inputs  = '{}' ;\r\n", joined(model.input_names));
  s += fmt::format("ADAMS_outputs = '{}' ;\r\n", joined(model.output_names));
  s += fmt::format("ADAMS_pinput = '.{}.ctrl_pinput' ;\r\n", prefix);
  s += fmt::format("ADAMS_poutput = '.{}.ctrl_poutput' ;\r\n", prefix);
  s += "ADAMS_uy_ids  = [\r\n";
  const std::size_t ids = model.input_names.size() + model.output_names.size();
  for (std::size_t i = 0; i < ids; ++i)
    s += fmt::format("                   {}\r\n", 101 + i);
  s += "                ] ;\r\n";
  s += "ADAMS_mode   = 'non-linear' ;\r\n";
  s += "disp( '%%%  INFO : ADAMS plant actuators names :' ) ;\r\n";
  s += "% Adams / MATLAB Interface - Release 2020.0.0\r\n";
  return s;
}

// MATRIXx FSAVE in the working model of docs/formats.md, "MATRIXx FSAVE": an 80-column header
// record, then per matrix a header "NAME rows cols imag(format)" and its values by column.
std::string fsave(const washer::StateSpaceModel& model) {
  std::string s = fmt::format("{:<80}\n", "MATRIXx VERSION 700  rtmor washer_multibody generator");
  const std::pair<const char*, const Eigen::MatrixXd*> matrices[] = {
      {"A", &model.A}, {"B", &model.B}, {"C", &model.C}, {"D", &model.D}};
  for (const auto& [name, m] : matrices) {
    s += fmt::format("{:<10}{:>5}{:>5}{:>5}(1P3E25.17)\n", name, m->rows(), m->cols(), 0);
    Eigen::Index k = 0;
    for (Eigen::Index j = 0; j < m->cols(); ++j) {
      for (Eigen::Index i = 0; i < m->rows(); ++i) {
        s += fmt::format("{:25.17E}", (*m)(i, j));
        if (++k % 3 == 0)
          s += "\n";
      }
    }
    if (k % 3 != 0)
      s += "\n";
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Writes the linearized multi-DOF front-loading washer in Adams export layouts"};
  std::string variant_name = "feet", base;
  bool with_fsave = false;
  washer::Parameters parameters;
  app.add_option("variant", variant_name, "feet (cabinet on compliant feet) or free (floating)")
      ->required()
      ->check(CLI::IsMember({"feet", "free"}));
  app.add_option("base", base,
                 "Output path without extension, e.g. models/washer_multibody/feet/washer")
      ->required();
  app.add_option("--modes", parameters.flexible_modes, "Flexible cabinet modes")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  app.add_flag("--fsave", with_fsave, "Also write BASE.mat in MATRIXx FSAVE layout");
  CLI11_PARSE(app, argc, argv);

  const auto variant =
      variant_name == "feet" ? washer::Variant::kFeet : washer::Variant::kFreeFloating;
  const washer::StateSpaceModel model = washer::build_washer_model(parameters, variant);
  const std::string prefix = base.substr(base.find_last_of('/') + 1);
  write_text(base + ".m", controls_script(prefix, model));
  write_text(base + ".a", table(model.A));
  write_text(base + ".b", table(model.B));
  write_text(base + ".c", table(model.C));
  write_text(base + ".d", table(model.D));
  if (with_fsave)
    write_text(base + ".mat", fsave(model));
  fmt::print("wrote {}.* : {} states, {} inputs, {} outputs\n", base, model.A.rows(),
             model.B.cols(), model.C.rows());
  return 0;
}
