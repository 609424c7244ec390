// The value-reading step that MATRIXx FSAVE and ADAMSMAT share: `count` numbers that follow a
// matrix header, by field width when the header declares a Fortran format, else as free-format
// tokens over as many lines as needed (a line may not hold values of the next header).
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "io/diagnostics.hpp"
#include "io/fortran_format.hpp"
#include "io/text_lines.hpp"

namespace rtmor {

// Reads `count` values after the reader's current line and passes each to store(k, value) in
// file order. Errors and warnings name the element through element(k).
void read_matrix_values(LineReader& reader, const std::optional<FortranFormat>& format, Index count,
                        const std::function<std::string(Index)>& element,
                        const std::function<void(Index, double)>& store, Diagnostics* diagnostics);

// Refuses a declared size before anything is allocated: rows*cols above
// ReaderOptions::max_matrix_elements, or `values` values that the rest of the file cannot hold
// (a record holds at most r formatted values; free tokens take at least 2 bytes each).
void check_declared_size(const LineReader& reader, long column, const std::string& name, Index rows,
                         Index cols, Index values, const std::optional<FortranFormat>& format,
                         long long max_elements);

// Splits a matrix header line into its blank-separated words and the parenthesized format that
// ends it, if any (the format may contain blanks and may touch the last word).
struct HeaderLine {
  std::vector<Token> words;
  std::optional<std::string> format;
  long format_column = 0;
};
HeaderLine split_header_line(const LineReader& reader);

}  // namespace rtmor
