// A model stored as a folder of MatrixMarket files (rtmor's own exchange layout):
//
//   A.mtx  B.mtx  C.mtx   required
//   D.mtx                 optional; zeros (p x m) when absent
//   E.mtx                 optional; descriptor matrix, identity when absent
//   signals.yaml          optional; `inputs`, `outputs`, `states` (lists of names) and
//                         `sample_time` (seconds, 0 or absent for continuous time)
//
// Provenance: format "matrix-market", SHA-256 over the files present, taken in the order above,
// each as its name, a newline, and its bytes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/reader_options.hpp"
#include "model/state_space.hpp"
#include "model/stored_model.hpp"

namespace rtmor {

// True when `path` is a folder holding at least A.mtx (an entry of that name, even a broken link:
// reading the folder then says what is wrong with it).
bool is_model_folder(const std::filesystem::path& path);

// The files of the folder a reader takes, those present of A.mtx, B.mtx, C.mtx, D.mtx, E.mtx and
// signals.yaml (in that order): for the build's dependencies (`rtmor compile --list-outputs`).
std::vector<std::filesystem::path> model_folder_files(const std::filesystem::path& folder);

// Reads the folder as a sparse descriptor model (matrices in whichever storage they use). The
// size lines of all files are checked against each other (and B, C, D, held dense, against
// `max_elements`) before any matrix is parsed.
SparseStateSpace read_sparse_model_folder(
    const std::filesystem::path& folder,
    long long max_elements = ReaderOptions{}.max_matrix_elements);

// Reads the folder in the form its files store it (model/state_space.hpp, StoredModel): dense
// when A.mtx is an `array` and there is no E.mtx (A's parsed values are the model's, with no
// sparse copy), sparse otherwise (as read_sparse_model_folder). The same checks and values.
StoredModel read_stored_model_folder(const std::filesystem::path& folder,
                                     long long max_elements = ReaderOptions{}.max_matrix_elements);

// Reads the folder as a dense model; a non-identity E is folded in (A <- E^-1 A, B <- E^-1 B).
// A model whose dense A would exceed `max_elements` is refused (InputError) before it is built.
StateSpace read_model_folder(const std::filesystem::path& folder,
                             long long max_elements = ReaderOptions{}.max_matrix_elements);

// Writes the model as a folder: dense matrices in `array` storage with 17 significant digits,
// and signals.yaml with the names, the units of the signals whose unit is known and the sample
// time. The folder is written atomically.
void write_model_folder(const StateSpace& model, const std::filesystem::path& folder);
void write_model_folder(const SparseStateSpace& model, const std::filesystem::path& folder);

}  // namespace rtmor
