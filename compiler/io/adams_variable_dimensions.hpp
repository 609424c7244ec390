// The dimension of each plant input and output variable of an Adams model, from the dataset
// (`.adm`) or the View commands (`.cmd`) that define it (docs/formats.md, "Units" and "Adams
// datasets and View commands").
//
// A plant output measures what its FUNCTION measures (io/adams_function_dimension.hpp; VARVAL
// followed to the variable it names). A plant input has no measure of its own (its FUNCTION is
// the placeholder 0 the Controls interface overwrites); it stands for what the force elements
// that apply it exert: a force when an SFORCE (TRANSLATION), VFORCE or a GFORCE's FX/FY/FZ has
// VARVAL(input) as a whole term of its function, a torque for an SFORCE (ROTATION), VTORQUE or
// a GFORCE's TX/TY/TZ, also through variables whose FUNCTION is VARVAL(input) (a chain of
// variables passes the value on). An input applied as a force by one element and as a torque by
// another, or by none, has an unknown dimension, with the reason.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "io/adams_function_dimension.hpp"
#include "support/errors.hpp"

namespace rtmor {

// What one source says about the dimension of one signal.
struct SignalDimension {
  FunctionDimension measure;
  std::string origin;  // "VARIABLE/8 FUNCTION = DX(9, 10)", "applied by SFORCE/3 (translation)"
  SourceLocation where;
};

struct AdamsVariable {
  std::string function;  // its FUNCTION expression, empty when it has none
  std::string label;     // "VARIABLE/8", "variable .Load_Test.Torque_rear": for messages
  SourceLocation where;
};

// One force or torque component whose value a function expression gives.
struct ForceComponent {
  std::string function;
  Dimension dimension;  // kForce or kTorque
  std::string label;    // "SFORCE/3 (translation)", "GFORCE/1 TX"
};

class AdamsVariables {
 public:
  // `normalize` turns a VARVAL reference into the key the variables are stored under (an
  // `.adm` id "007" -> "7"; a `.cmd` name without its leading '.').
  explicit AdamsVariables(std::function<std::string(std::string_view)> normalize)
      : normalize_(std::move(normalize)) {}

  void add_variable(std::string_view reference, AdamsVariable variable);
  void add_force(ForceComponent force);

  // What the variable measures as a plant output.
  SignalDimension output_dimension(std::string_view reference) const;
  // What it stands for as a plant input.
  SignalDimension input_dimension(std::string_view reference) const;

 private:
  struct Use {
    Dimension dimension;
    std::string label;
  };
  FunctionDimension measured(const std::string& key, std::map<std::string, int>& state) const;
  std::vector<Use> applied(const std::string& key, std::map<std::string, bool>& visited) const;

  std::function<std::string(std::string_view)> normalize_;
  std::map<std::string, AdamsVariable> variables_;
  std::vector<ForceComponent> forces_;
  mutable std::map<std::string, FunctionDimension> measured_cache_;
};

}  // namespace rtmor
