// The one entry point that turns a path given by the user into a model.
//
// The reader is chosen from the content (never from the file name): a folder with A.mtx is a
// MatrixMarket model folder; a file, or the base path of a bundle of sibling files, is an Adams /
// MotionSolve export (io/bundle.hpp, io/format_detection.hpp). Each reader validates what it
// returns (model/state_space.hpp). Warnings go to `diagnostics` (null drops them).
#pragma once

#include <filesystem>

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
