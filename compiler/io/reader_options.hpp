// The assumptions of the Adams readers that no document or real file confirms (the hypotheses,
// [H], of docs/formats.md, "What the layouts rest on"), gathered in one place so that a user
// (command line or YAML spec) can change them when a real export turns out to differ.
#pragma once

#include <string>
#include <vector>

namespace rtmor {

enum class ValueOrder {
  kColumnMajor,  // Fortran storage order, the FSAVE default [H]
  kRowMajor,
};

struct ReaderOptions {
  // MATRIXx FSAVE (docs/formats.md, "MATRIXx FSAVE"): order of the ROWS*COLS values of each matrix.
  ValueOrder fsave_order = ValueOrder::kColumnMajor;

  // Numeric tables (docs/formats.md, "Numeric tables"): read a leading `rows cols` line. Never
  // guessed: a 1x2 matrix of whole numbers looks exactly like such a line.
  bool table_size_line = false;

  // Variable names of A, B, C, D in MATLAB scripts, Controls scripts, FSAVE and ADAMSMAT files,
  // matched case-insensitively, first match wins.
  std::vector<std::string> a_names = {"ADAMS_a", "A"};
  std::vector<std::string> b_names = {"ADAMS_b", "B"};
  std::vector<std::string> c_names = {"ADAMS_c", "C"};
  std::vector<std::string> d_names = {"ADAMS_d", "D"};

  // File name patterns of the one-matrix-per-file tables of a bundle (docs/formats.md, "Bundles and
  // names"); `{base}` is the bundle's base path and `{m}` the matrix letter (a, b, c, d), matched
  // case-insensitively.
  std::vector<std::string> table_patterns = {"{base}.{m}", "{base}_{m}", "{base}{m}",
                                             "{base}_{m}.dat", "{base}.{m}.txt"};

  // PINPUT / POUTPUT statement ids to take from an .adm holding several (0: the only one, or the
  // one a Controls script names).
  long pinput_id = 0;
  long poutput_id = 0;

  // Largest matrix (rows * cols) a header or `zeros(r,c)` may declare: a guard against a
  // corrupt size line allocating gigabytes before any value is read (1e8 doubles = 800 MB).
  long long max_matrix_elements = 100000000;

  // Accept near misses with a warning instead of an error: `MATRIXX` in another case
  // (docs/formats.md, "Format detection").
  bool lenient = false;
};

// Index (0..3 for A..D) of the model matrix `name` stands for, or -1.
int model_matrix_index(const ReaderOptions& options, const std::string& name);

// Position of `name` in its candidate list (0 = preferred), or -1.
int model_matrix_rank(const ReaderOptions& options, const std::string& name);

}  // namespace rtmor
