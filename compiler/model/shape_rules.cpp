#include "model/shape_rules.hpp"

#include <fmt/format.h>

#include "support/errors.hpp"

namespace rtmor {

std::string shape_text(Index rows, Index cols) {
  return fmt::format("{}x{}", rows, cols);
}

void validate_shapes(Index a_rows, Index a_cols, Index b_rows, Index b_cols, Index c_rows,
                     Index c_cols, Index d_rows, Index d_cols, const std::string& source) {
  const SourceLocation where{source};
  if (a_rows != a_cols)
    throw InputError(where, "A is " + shape_text(a_rows, a_cols) + " but must be square");
  if (a_rows < 1)
    throw InputError(where, "A is empty; a model needs at least one state");
  const std::string a = shape_text(a_rows, a_cols);
  if (b_rows != a_rows)
    throw InputError(where, "B is " + shape_text(b_rows, b_cols) + " but A is " + a);
  if (c_cols != a_rows)
    throw InputError(where, "C is " + shape_text(c_rows, c_cols) + " but A is " + a);
  if (d_rows != c_rows || d_cols != b_cols) {
    throw InputError(where, "D is " + shape_text(d_rows, d_cols) + " but C is " +
                                shape_text(c_rows, c_cols) + " and B is " +
                                shape_text(b_rows, b_cols) + " (D must be " +
                                shape_text(c_rows, b_cols) + ")");
  }
}

}  // namespace rtmor
