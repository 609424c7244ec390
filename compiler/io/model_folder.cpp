#include "io/model_folder.hpp"

#include <map>

#include "io/matrix_market.hpp"
#include "io/signals_file.hpp"
#include "support/errors.hpp"
#include "support/file_io.hpp"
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

FolderContents read_folder(const fs::path& folder) {
  if (!fs::is_directory(folder)) {
    throw InputError({folder.string()}, "expected a model folder with A.mtx, B.mtx and C.mtx");
  }
  FolderContents contents;
  std::string digest_input;
  for (const char* name : {"A", "B", "C", "D", "E"}) {
    const fs::path file = folder / (std::string(name) + ".mtx");
    if (!fs::exists(file)) {
      if (std::string_view(name) == "A" || std::string_view(name) == "B" ||
          std::string_view(name) == "C") {
        throw InputError({file.string()},
                         std::string("missing: a model folder needs ") + name + ".mtx");
      }
      continue;
    }
    const std::string bytes = read_file_bytes(file);
    digest_input += std::string(name) + ".mtx\n" + bytes;
    contents.matrices.emplace(name, parse_matrix_market(bytes, file.string()));
  }
  const fs::path signals_path = folder / "signals.yaml";
  if (fs::exists(signals_path)) {
    const std::string bytes = read_file_bytes(signals_path);
    digest_input += "signals.yaml\n" + bytes;
    contents.signals = parse_signals_file(bytes, signals_path.string());
  }
  contents.sha256 = sha256_hex(digest_input);
  return contents;
}

template <typename Model>
void apply_signals(Model& model, const FolderContents& contents, const fs::path& folder) {
  model.input_names = contents.signals.inputs;
  model.output_names = contents.signals.outputs;
  model.state_names = contents.signals.states;
  model.sample_time = contents.signals.sample_time;
  fill_default_names(model);
  model.provenance = {folder.string(), kFormatName, contents.sha256};
  model.units.source = "default";
}

SignalsFile signals_of(const std::vector<std::string>& inputs,
                       const std::vector<std::string>& outputs,
                       const std::vector<std::string>& states, double sample_time) {
  SignalsFile signals;
  signals.inputs = inputs;
  signals.outputs = outputs;
  signals.states = states;
  signals.sample_time = sample_time;
  return signals;
}

}  // namespace

bool is_model_folder(const fs::path& path) {
  std::error_code ec;
  return fs::is_directory(path, ec) && fs::exists(path / "A.mtx", ec);
}

SparseStateSpace read_sparse_model_folder(const fs::path& folder) {
  const FolderContents contents = read_folder(folder);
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

StateSpace read_model_folder(const fs::path& folder) {
  const SparseStateSpace sparse = read_sparse_model_folder(folder);
  return to_dense(sparse);
}

void write_model_folder(const StateSpace& model, const fs::path& folder) {
  validate(model, folder.string());
  std::map<std::string, std::string> files;
  files["A.mtx"] = format_matrix_market(model.A);
  files["B.mtx"] = format_matrix_market(model.B);
  files["C.mtx"] = format_matrix_market(model.C);
  files["D.mtx"] = format_matrix_market(model.D);
  files["signals.yaml"] = format_signals_file(
      signals_of(model.input_names, model.output_names, model.state_names, model.sample_time));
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
  files["signals.yaml"] = format_signals_file(
      signals_of(model.input_names, model.output_names, model.state_names, model.sample_time));
  write_folder_atomically(folder, files);
}

}  // namespace rtmor
