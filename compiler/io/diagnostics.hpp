// Warnings a reader raises without failing: blank Fortran fields, a DOS end-of-file byte, a very
// large model, values that hint at a unit problem, matrices kept but not used.
//
// A reader appends to a Diagnostics list it is given (or to none: a null pointer drops them); the
// CLI prints each one on stderr as `rtmor: warning: file:line:col: message`. Errors are not
// diagnostics: they are thrown as InputError (support/errors.hpp).
#pragma once

#include <string>
#include <vector>

#include "support/errors.hpp"

namespace rtmor {

struct Diagnostic {
  SourceLocation where;
  std::string message;
};

using Diagnostics = std::vector<Diagnostic>;

// Appends a warning when `sink` is not null.
inline void warn(Diagnostics* sink, SourceLocation where, std::string message) {
  if (sink != nullptr)
    sink->push_back({std::move(where), std::move(message)});
}

}  // namespace rtmor
