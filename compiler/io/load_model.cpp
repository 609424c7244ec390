#include "io/load_model.hpp"

#include "io/model_folder.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void unknown_model(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw InputError({path.string()}, "no such file or folder");
  if (fs::is_directory(path, ec)) {
    throw InputError({path.string()},
                     "this folder holds no model: expected A.mtx, B.mtx, C.mtx "
                     "(and optionally D.mtx, E.mtx, signals.yaml)");
  }
  throw InputError({path.string()},
                   "not a model rtmor can read: expected a MatrixMarket model "
                   "folder");
}

}  // namespace

StateSpace load_model(const fs::path& path) {
  if (is_model_folder(path))
    return read_model_folder(path);
  unknown_model(path);
}

SparseStateSpace load_sparse_model(const fs::path& path) {
  if (is_model_folder(path))
    return read_sparse_model_folder(path);
  unknown_model(path);
}

}  // namespace rtmor
