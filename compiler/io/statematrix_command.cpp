#include "io/statematrix_command.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <optional>

namespace rtmor {
namespace {

// The plant element of one direction (input or output) as the commands need it.
struct PlantChoice {
  std::vector<std::string> names;  // as the files write them (several from a Controls script)
  long id = 0;                     // Adams id, 0 when no file gives it
};

PlantChoice plant_choice(const std::vector<const SourceContent*>& sources,
                         std::vector<std::string> SourceContent::*controls_names,
                         std::optional<PlantElement> SourceContent::*used) {
  PlantChoice choice;
  for (const auto* s : sources) {
    if (choice.names.empty() && !(s->*controls_names).empty())
      choice.names = s->*controls_names;
  }
  for (const auto* s : sources) {
    const auto& element = s->*used;
    if (!element)
      continue;
    if (choice.names.empty() && !element->name.empty())
      choice.names = {element->name};
    if (choice.id == 0)
      choice.id = element->id;
  }
  return choice;
}

// The model: what a `.cmd` or `.adm` says, else the first part of a full element name
// (`.washer.ctrl_pinput`); empty when nothing says.
std::string model_of(const std::vector<const SourceContent*>& sources,
                     const std::vector<PlantChoice>& choices) {
  for (const char* format : {"adams-view-commands", "adm-dataset"}) {
    for (const auto* s : sources) {
      if (s->format == format && !s->model_name.empty())
        return s->model_name;
    }
  }
  for (const auto& choice : choices) {
    for (const auto& name : choice.names) {
      const std::size_t dot = name.find('.', 1);
      if (name.size() > 1 && name.front() == '.' && dot != std::string::npos)
        return name.substr(1, dot - 1);
    }
  }
  return {};
}

// An element's Adams View full name: as written when it starts with '.', else under the model
// (the Controls script and the `.adm` leave the model out: `Controls_Plant_1.ctrl_pinput`).
std::string full_name(const std::string& name, const std::string& model) {
  if (name.front() == '.')
    return name;
  return fmt::format(".{}.{}", model.empty() ? "<model>" : model, name);
}

std::string full_names(const PlantChoice& choice, const std::string& model, const char* kind) {
  if (choice.names.empty())
    return fmt::format("<plant {}>", kind);
  std::vector<std::string> full;
  for (const auto& name : choice.names)
    full.push_back(full_name(name, model));
  return fmt::format("{}", fmt::join(full, ","));
}

}  // namespace

std::string names_only_message(const std::vector<const SourceContent*>& sources,
                               const std::string& output_stem) {
  std::vector<std::string> listed;
  bool controls = false, motionsolve = false;
  for (const auto* s : sources) {
    listed.push_back(fmt::format("{} ({})", s->file, s->format));
    controls = controls || s->format == "controls-script";
    motionsolve = motionsolve || s->format == "motionsolve-xml";
  }
  const PlantChoice input =
      plant_choice(sources, &SourceContent::pinput_elements, &SourceContent::pinput_used);
  const PlantChoice output =
      plant_choice(sources, &SourceContent::poutput_elements, &SourceContent::poutput_used);
  const std::string model = model_of(sources, {input, output});
  const std::string file_name =
      (output_stem.empty() ? std::string("plant") : output_stem) + "_linear";
  const auto id_text = [](long id, const char* kind) {
    return id > 0 ? fmt::format("{}", id) : fmt::format("<{} id>", kind);
  };

  std::vector<std::string> unknown;
  if (model.empty())
    unknown.push_back("the model's name (<model>)");
  if (input.names.empty())
    unknown.push_back("the plant input (<plant input>)");
  if (output.names.empty())
    unknown.push_back("the plant output (<plant output>)");
  if (input.id == 0 || output.id == 0)
    unknown.push_back("the PINPUT and POUTPUT ids (the .adm says them)");

  std::string message = fmt::format(
      "no state matrices: {} hold{} names only{}; rtmor needs A, B, C, D. Adams writes them when "
      "it linearizes the plant at an operating point, in Adams View with\n"
      "  simulation single_run statematrix model_name=.{} plant_input_name={} "
      "plant_output_name={} matrix_format=matlab file_name={}\n"
      "or in an Adams Solver command file (.acf), after the simulation that reaches the "
      "operating point, with\n"
      "  LINEAR/STATEMAT, PINPUT={}, POUTPUT={}, FORMAT=MATLAB, FILE={}\n"
      "then run rtmor on what Adams wrote (rtmor info {}); matrix_format=matrix_x "
      "(FORMAT=MATRIXX) writes MATRIXx FSAVE instead, which rtmor reads as well",
      fmt::join(listed, ", "), listed.size() == 1 ? "s" : "",
      controls ? " (a Controls plant export made with ADAMS_mode = 'non-linear' holds no "
                 "matrices)"
               : "",
      model.empty() ? "<model>" : model, full_names(input, model, "input"),
      full_names(output, model, "output"), file_name, id_text(input.id, "PINPUT"),
      id_text(output.id, "POUTPUT"), file_name, file_name);
  if (!unknown.empty()) {
    message +=
        fmt::format("; the files at hand do not say {}: fill in yours", fmt::join(unknown, ", "));
  }
  if (motionsolve) {
    message +=
        "; MotionSolve writes the .a .b .c .d files of a linear analysis whose "
        "Param_Linear sets write_matlabfiles";
  }
  return message;
}

}  // namespace rtmor
