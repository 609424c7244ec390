// The one entry point that turns a path given by the user into a model.
//
// The reader is chosen from the content (never from the file name): a folder with A.mtx is a
// MatrixMarket model folder; a file, or the base path of a bundle of sibling files, is an Adams /
// MotionSolve export (io/bundle.hpp, io/format_detection.hpp). Each reader validates what it
// returns (model/state_space.hpp). Warnings go to `diagnostics` (null drops them).
#pragma once

#include <filesystem>
#include <vector>

#include "io/diagnostics.hpp"
#include "io/reader_options.hpp"
#include "model/state_space.hpp"
#include "model/stored_model.hpp"
#include "model/unit_scaling.hpp"

namespace rtmor {

struct LoadOptions {
  ReaderOptions reader;
  UnitOptions units;
};

StateSpace load_model(const std::filesystem::path& path, const LoadOptions& options = {},
                      Diagnostics* diagnostics = nullptr);

// The files the readers above read for `path` (a model folder's matrices and signals.yaml, an
// export's bundle), without reading the model: what a build must depend on
// (`rtmor compile --list-outputs`). InputError when `path` holds no model.
std::vector<std::filesystem::path> model_source_files(const std::filesystem::path& path,
                                                      const ReaderOptions& options = {});

// The same model in sparse descriptor form (for the large-model path).
SparseStateSpace load_sparse_model(const std::filesystem::path& path,
                                   const LoadOptions& options = {},
                                   Diagnostics* diagnostics = nullptr);

// The same model in the form its source stores it (model/state_space.hpp, StoredModel): a
// folder as read_stored_model_folder, an Adams export dense. For the commands whose path choice
// decides which form is needed (hsv, reduce).
StoredModel load_stored_model(const std::filesystem::path& path, const LoadOptions& options = {},
                              Diagnostics* diagnostics = nullptr);

}  // namespace rtmor
