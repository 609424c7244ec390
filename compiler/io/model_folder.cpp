#include "io/model_folder.hpp"

#include <fmt/format.h>

#include <map>
#include <utility>

#include "io/matrix_market.hpp"
#include "io/signals_file.hpp"
#include "model/shape_rules.hpp"
#include "support/errors.hpp"
#include "support/file_io.hpp"
#include "support/input_file.hpp"
#include "support/output_files.hpp"
#include "support/sha256.hpp"

namespace rtmor {
namespace fs = std::filesystem;

namespace {

constexpr const char* kFormatName = "matrix-market";

struct FolderContents {
  std::map<std::string, MatrixMarketMatrix> matrices;
  SignalsFile signals;
  std::string sha256;
};

// The shapes the size lines declare, checked against each other before any matrix is parsed:
// otherwise a few bytes declaring a 10^8 x 10^8 A would allocate its column index and 10^8
// default state names (gigabytes) before B's size gave it away. B, C and D are used dense, so
// each must also fit the element limit even when stored as coordinates.
void check_declared_shapes(const std::map<std::string, std::pair<fs::path, std::string>>& files,
                           const fs::path& folder, long long max_elements) {
  std::map<std::string, MatrixMarketSize> size;
  for (const auto& [name, file] : files)
    size.emplace(name, read_matrix_market_size(file.second, file.first.string()));
  const MatrixMarketSize& a = size.at("A");
  const MatrixMarketSize& b = size.at("B");
  const MatrixMarketSize& c = size.at("C");
  const auto d = size.find("D");
  validate_shapes(a.rows, a.cols, b.rows, b.cols, c.rows, c.cols,
                  d == size.end() ? c.rows : d->second.rows,
                  d == size.end() ? b.cols : d->second.cols, folder.string());
  if (const auto e = size.find("E");
      e != size.end() && (e->second.rows != a.rows || e->second.cols != a.cols)) {
    throw InputError(
        {files.at("E").first.string()},
        fmt::format("E is {}x{} but A is {}x{}", e->second.rows, e->second.cols, a.rows, a.cols));
  }
  for (const char* name : {"B", "C", "D"}) {
    const auto it = size.find(name);
    if (it == size.end())
      continue;
    const double elements =
        static_cast<double>(it->second.rows) * static_cast<double>(it->second.cols);
    if (elements > static_cast<double>(max_elements)) {
      throw InputError({files.at(name).first.string()},
                       fmt::format("{} is {}x{}, larger than the limit of {} elements ({} is held "
                                   "dense, also when the file stores it as coordinates)",
                                   name, it->second.rows, it->second.cols, max_elements, name));
    }
  }
}

FolderContents read_folder(const fs::path& folder, long long max_elements) {
  if (!fs::is_directory(folder)) {
    throw InputError({folder.string()}, "expected a model folder with A.mtx, B.mtx and C.mtx");
  }
  FolderContents contents;
  Sha256 digest;
  std::map<std::string, std::pair<fs::path, std::string>> files;  // name -> path, bytes
  for (const char* name : {"A", "B", "C", "D", "E"}) {
    const fs::path file = folder / (std::string(name) + ".mtx");
    // A link that loops or points nowhere is read (and reported), not taken for a missing file.
    if (!entry_exists(file)) {
      if (std::string_view(name) == "A" || std::string_view(name) == "B" ||
          std::string_view(name) == "C") {
        throw InputError({file.string()},
                         std::string("missing: a model folder needs ") + name + ".mtx");
      }
      continue;
    }
    std::string bytes = read_file_bytes(file);
    digest.update(std::string(name) + ".mtx\n").update(bytes);
    files.emplace(name, std::pair{file, std::move(bytes)});
  }
  check_declared_shapes(files, folder, max_elements);
  for (auto& [name, file] : files) {
    contents.matrices.emplace(name,
                              parse_matrix_market(file.second, file.first.string(), max_elements));
    std::string().swap(file.second);  // the text is parsed: its memory serves the next steps
  }
  const fs::path signals_path = folder / "signals.yaml";
  if (entry_exists(signals_path)) {
    const std::string bytes = read_file_bytes(signals_path);
    digest.update("signals.yaml\n").update(bytes);
    contents.signals = parse_signals_file(bytes, signals_path.string());
  }
  contents.sha256 = digest.hex();
  return contents;
}

template <typename Model>
void apply_signals(Model& model, const FolderContents& contents, const fs::path& folder) {
  model.input_names = contents.signals.inputs;
  model.output_names = contents.signals.outputs;
  model.input_units = contents.signals.input_units;
  model.output_units = contents.signals.output_units;
  model.state_names = contents.signals.states;
  model.sample_time = contents.signals.sample_time;
  fill_default_names(model);
  model.provenance = {folder.string(), kFormatName, contents.sha256};
  model.units.source = "default";
}

template <typename Model>
SignalsFile signals_of(const Model& model) {
  SignalsFile signals;
  signals.inputs = model.input_names;
  signals.outputs = model.output_names;
  signals.input_units = model.input_units;
  signals.output_units = model.output_units;
  signals.states = model.state_names;
  signals.sample_time = model.sample_time;
  return signals;
}

}  // namespace

std::vector<fs::path> model_folder_files(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const char* name : {"A.mtx", "B.mtx", "C.mtx", "D.mtx", "E.mtx", "signals.yaml"}) {
    if (entry_exists(folder / name))
      files.push_back(folder / name);
  }
  return files;
}

bool is_model_folder(const fs::path& path) {
  std::error_code ec;
  return fs::is_directory(path, ec) && entry_exists(path / "A.mtx");
}

namespace {

SparseStateSpace sparse_model(const FolderContents& contents, const fs::path& folder) {
  SparseStateSpace model;
  model.A = contents.matrices.at("A").to_sparse();
  model.B = contents.matrices.at("B").to_dense();
  model.C = contents.matrices.at("C").to_dense();
  if (const auto d = contents.matrices.find("D"); d != contents.matrices.end()) {
    model.D = d->second.to_dense();
  } else {
    model.D = Matrix::Zero(model.C.rows(), model.B.cols());
  }
  if (const auto e = contents.matrices.find("E"); e != contents.matrices.end()) {
    model.E = e->second.to_sparse();
  }
  apply_signals(model, contents, folder);
  validate(model, folder.string());
  return model;
}

// The folder's model as it is stored: A in `array` storage and no E.mtx give the dense model
// with A taken over from the parse, everything else the sparse one.
StoredModel stored_model(FolderContents& contents, const fs::path& folder) {
  MatrixMarketMatrix& a = contents.matrices.at("A");
  if (a.is_sparse || contents.matrices.count("E") > 0)
    return sparse_model(contents, folder);
  StateSpace model;
  model.A = std::move(a.dense);
  model.B = contents.matrices.at("B").to_dense();
  model.C = contents.matrices.at("C").to_dense();
  if (const auto d = contents.matrices.find("D"); d != contents.matrices.end()) {
    model.D = d->second.to_dense();
  } else {
    model.D = Matrix::Zero(model.C.rows(), model.B.cols());
  }
  apply_signals(model, contents, folder);
  validate(model, folder.string());
  return model;
}

}  // namespace

SparseStateSpace read_sparse_model_folder(const fs::path& folder, long long max_elements) {
  return sparse_model(read_folder(folder, max_elements), folder);
}

StoredModel read_stored_model_folder(const fs::path& folder, long long max_elements) {
  FolderContents contents = read_folder(folder, max_elements);
  return stored_model(contents, folder);
}

StateSpace read_model_folder(const fs::path& folder, long long max_elements) {
  const SparseStateSpace sparse = read_sparse_model_folder(folder, max_elements);
  const double n = static_cast<double>(sparse.states());
  if (n * n > static_cast<double>(max_elements)) {
    throw InputError({folder.string()},
                     fmt::format("the model has {} states: as a dense model A would hold {}x{} "
                                 "elements, above the limit of {}; this command needs the dense "
                                 "model (rtmor info, hsv and reduce read large models sparse)",
                                 sparse.states(), sparse.states(), sparse.states(), max_elements));
  }
  return to_dense(sparse);
}

void write_model_folder(const StateSpace& model, const fs::path& folder) {
  validate(model, folder.string());
  std::map<std::string, std::string> files;
  files["A.mtx"] = format_matrix_market(model.A);
  files["B.mtx"] = format_matrix_market(model.B);
  files["C.mtx"] = format_matrix_market(model.C);
  files["D.mtx"] = format_matrix_market(model.D);
  files["signals.yaml"] = format_signals_file(signals_of(model));
  write_folder_atomically(folder, files);
}

void write_model_folder(const SparseStateSpace& model, const fs::path& folder) {
  validate(model, folder.string());
  std::map<std::string, std::string> files;
  files["A.mtx"] = format_matrix_market(model.A);
  if (!model.has_identity_E())
    files["E.mtx"] = format_matrix_market(model.E);
  files["B.mtx"] = format_matrix_market(model.B);
  files["C.mtx"] = format_matrix_market(model.C);
  files["D.mtx"] = format_matrix_market(model.D);
  files["signals.yaml"] = format_signals_file(signals_of(model));
  write_folder_atomically(folder, files);
}

}  // namespace rtmor
