// Choosing the plant input (output, state) element whose variables give the signal names, when a
// dataset or command file defines several: the one an option gives, else the only one, else the
// one the Controls script names (docs/formats.md, "Adams datasets and View commands").
//
// Shared by the `.adm` reader (PINPUT/id statements) and the Adams View `.cmd` reader
// (`data_element create plant input` commands), which name the same elements differently.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rtmor {

struct PlantElement {
  long id = 0;        // the Adams id (PINPUT/id, adams_id = ...); 0 when not given
  std::string name;   // the element's Adams View name, as the file writes it
  std::string label;  // how an error message lists it, e.g. "PINPUT/1 'ctrl_pinput'"
  long line = 0;
};

// Index into `candidates` of the element to use:
//   * `wanted_id` > 0: the one with that id (error naming `option` if none has it);
//   * exactly one candidate: that one;
//   * one Controls element name: the candidate whose name equals it or ends with "." + it
//     (the Controls script may leave out the model or subsystem prefix);
//   * otherwise an error at the second candidate's line listing them all, naming `option`.
// nullopt when there are no candidates. `kind` is the plural the message uses
// ("POUTPUT statements").
std::optional<std::size_t> choose_plant_element(const std::vector<PlantElement>& candidates,
                                                long wanted_id,
                                                const std::vector<std::string>& element_names,
                                                std::string_view kind, std::string_view option,
                                                const std::string& file);

}  // namespace rtmor
