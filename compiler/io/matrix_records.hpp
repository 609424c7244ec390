// What MATRIXx FSAVE and ADAMSMAT share: reading the `count` numbers that follow a matrix
// header, by field width when the header declares a Fortran format, else as free-format tokens
// over as many lines as needed (a line may not hold values of the next header); reading a full
// matrix in row or column order; and sorting the matrices of a file into A, B, C, D and others.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "io/diagnostics.hpp"
#include "io/fortran_format.hpp"
#include "io/reader_options.hpp"
#include "io/source_content.hpp"
#include "io/text_lines.hpp"

namespace rtmor {

// Reads `count` values after the reader's current line and passes each to store(k, value) in
// file order. Errors and warnings name the element through element(k). With a format, `group`
// is read_formatted_values' (values that may start a record of their own; 0: one list); free
// tokens may spread over the lines in any way.
void read_matrix_values(LineReader& reader, const std::optional<FortranFormat>& format, Index count,
                        Index group, const std::function<std::string(Index)>& element,
                        const std::function<void(Index, double)>& store, Diagnostics* diagnostics);

// How the formatted records of a full matrix are laid out.
enum class RecordLayout {
  kOneList,              // all values as one list (MATRIXx FSAVE)
  kRowsMayStartRecords,  // a row (RORDER) or column (CORDER) may start a record (ADAMSMAT)
};

// A dense rows x cols matrix whose values follow in row order (`by_rows`) or column order;
// errors name the element as NAME(i,j), 1-based.
Matrix read_full_matrix(LineReader& reader, const std::optional<FortranFormat>& format,
                        const std::string& name, Index rows, Index cols, bool by_rows,
                        RecordLayout layout, Diagnostics* diagnostics);

// Sorts the matrices of one file: a matrix that stands for A, B, C or D (model_matrix_index)
// goes into `content` (a second one for the same slot is an InputError at `where` naming the
// first), any other is listed in `others` for warn_other_matrices.
void keep_model_matrix(SourceContent& content, const ReaderOptions& options,
                       const std::string& name, Matrix matrix, const SourceLocation& where,
                       std::vector<std::string>& others);

// One warning naming the matrices of `file` that are not part of the model, if any.
void warn_other_matrices(Diagnostics* diagnostics, const std::string& file,
                         const std::vector<std::string>& others);

// Refuses a declared size before anything is allocated: rows*cols above
// ReaderOptions::max_matrix_elements, or `values` values that the rest of the file cannot hold
// (a record holds at most as many formatted values as the format has fields; free tokens take at
// least 2 bytes each).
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
