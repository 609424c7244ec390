// The one entry point that turns a path given by the user into a model.
//
// The reader is chosen from the content (never from the file name): a folder with A.mtx is a
// MatrixMarket model folder. Each reader validates what it returns (model/state_space.hpp).
#pragma once

#include <filesystem>

#include "model/state_space.hpp"

namespace rtmor {

StateSpace load_model(const std::filesystem::path& path);

// The same model in sparse descriptor form (for the large-model path).
SparseStateSpace load_sparse_model(const std::filesystem::path& path);

}  // namespace rtmor
