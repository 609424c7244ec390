#include <doctest/doctest.h>

#include <fstream>

#include "io/load_model.hpp"
#include "io/model_folder.hpp"
#include "support/errors.hpp"
#include "support/sha256.hpp"
#include "support/temp_dir.hpp"
#include "support/two_mass.hpp"

using rtmor::Matrix;
using rtmor::test::TempDir;

namespace {

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// 2 E x' = diag(-2, -4) x + 2 u, y = x1 + x2: E != I, no D.mtx, no signals.yaml.
void write_descriptor_folder(const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  write_text(folder / "A.mtx",
             "%%MatrixMarket matrix coordinate real general\n2 2 2\n1 1 -2\n2 2 -4\n");
  write_text(folder / "E.mtx",
             "%%MatrixMarket matrix coordinate real general\n2 2 2\n1 1 2\n2 2 2\n");
  write_text(folder / "B.mtx", "%%MatrixMarket matrix array real general\n2 1\n2\n2\n");
  write_text(folder / "C.mtx", "%%MatrixMarket matrix array real general\n1 2\n1\n1\n");
}

}  // namespace

TEST_CASE("a model folder round-trips with names and sample time") {
  TempDir dir;
  rtmor::StateSpace model = rtmor::test::TwoMass{}.model();
  model.sample_time = 2e-4;
  model.input_names = {"strut force"};  // a name that is not an identifier survives as written
  model.output_names = {"x1", "123"};   // and so does one YAML would read as a number
  rtmor::write_model_folder(model, dir / "m");
  const rtmor::StateSpace back = rtmor::read_model_folder(dir / "m");
  CHECK(back.A == model.A);
  CHECK(back.B == model.B);
  CHECK(back.C == model.C);
  CHECK(back.D == model.D);
  CHECK(back.sample_time == model.sample_time);
  CHECK(back.input_names == model.input_names);
  CHECK(back.output_names == model.output_names);
  CHECK(back.state_names == model.state_names);
  CHECK(back.provenance.format == "matrix-market");
  CHECK(back.provenance.source_path == (dir / "m").string());
  CHECK(back.provenance.sha256.size() == 64);
}

TEST_CASE("D defaults to zeros, names to x1.., and E is folded into the dense model") {
  TempDir dir;
  write_descriptor_folder(dir / "m");
  const rtmor::SparseStateSpace sparse = rtmor::read_sparse_model_folder(dir / "m");
  CHECK_FALSE(sparse.has_identity_E());
  CHECK(sparse.D == Matrix::Zero(1, 1));
  CHECK(sparse.input_names == std::vector<std::string>{"u1"});
  const rtmor::StateSpace dense = rtmor::read_model_folder(dir / "m");
  Matrix expected_a(2, 2);
  expected_a << -1, 0, 0, -2;
  CHECK(dense.A == expected_a);
  CHECK(dense.B == Matrix::Ones(2, 1));
  // The digest covers each file's name and bytes in the fixed order A, B, C, D, E.
  std::string digest_input;
  for (const char* name : {"A", "B", "C", "E"}) {
    std::ifstream in(dir / "m" / (std::string(name) + ".mtx"), std::ios::binary);
    digest_input +=
        std::string(name) + ".mtx\n" + std::string(std::istreambuf_iterator<char>(in), {});
  }
  CHECK(dense.provenance.sha256 == rtmor::sha256_hex(digest_input));
}

TEST_CASE("units on a sparse descriptor folder keep it sparse, E untouched") {
  TempDir dir;
  write_descriptor_folder(dir / "m");
  // The output's unit is stated in signals.yaml (a length option applies to no signal of a
  // folder: its signals carry their own units).
  write_text(dir / "m" / "signals.yaml", "outputs: [{name: y, unit: mm}]\n");
  rtmor::LoadOptions options;
  options.units.time = "ms";
  const rtmor::SparseStateSpace sparse = rtmor::load_sparse_model(dir / "m", options);
  REQUIRE_FALSE(sparse.has_identity_E());
  CHECK(Matrix(sparse.E) == Matrix(Matrix::Identity(2, 2) * 2.0));
  CHECK(sparse.A.nonZeros() == 2);
  Matrix expected_a(2, 2);
  expected_a << -2000, 0, 0, -4000;
  CHECK(Matrix(sparse.A) == expected_a);
  CHECK(sparse.C == Matrix::Constant(1, 2, 1e-3));
  // The dense load of the same folder and options is the same model.
  const rtmor::StateSpace dense = rtmor::load_model(dir / "m", options);
  const rtmor::StateSpace folded = rtmor::to_dense(sparse);
  CHECK(folded.A == dense.A);
  CHECK(folded.B == dense.B);
  CHECK(folded.C == dense.C);
  CHECK(folded.units.source == dense.units.source);
}

TEST_CASE("signals.yaml errors name the file and line") {
  TempDir dir;
  rtmor::write_model_folder(rtmor::test::TwoMass{}.model(), dir / "m");
  write_text(dir / "m" / "signals.yaml", "inputs: [force]\noutputs: [a, b]\ncolour: red\n");
  try {
    rtmor::read_model_folder(dir / "m");
    FAIL("expected an error");
  } catch (const rtmor::InputError& e) {
    CHECK(e.where().line == 3);
    CHECK(e.message() ==
          "unknown key 'colour'; expected inputs, outputs, states, input_units, output_units or "
          "sample_time");
  }
  write_text(dir / "m" / "signals.yaml", "inputs: [force]\noutputs: [a]\n");
  try {
    rtmor::read_model_folder(dir / "m");
    FAIL("expected an error");
  } catch (const rtmor::InputError& e) {
    CHECK(e.message() == "1 output names for 2 outputs");
  }
  write_text(dir / "m" / "signals.yaml", "inputs: force\n");
  try {
    rtmor::read_model_folder(dir / "m");
    FAIL("expected an error");
  } catch (const rtmor::InputError& e) {
    CHECK(e.where().line == 1);
    CHECK(e.message() == "'inputs' must be a list of names, e.g. [name1, name2]");
  }
  // A name that is not UTF-8 text without control characters (model/identifiers.hpp), at its
  // line and column.
  write_text(dir / "m" / "signals.yaml", "inputs: [force]\noutputs: [a, \"y\\nz\"]\n");
  try {
    rtmor::read_model_folder(dir / "m");
    FAIL("expected an error");
  } catch (const rtmor::InputError& e) {
    CHECK(e.where().line == 2);
    CHECK(e.where().column == 14);
    CHECK(e.message() ==
          "the name 'y\\x0az' in 'outputs' is not UTF-8 text without control characters: byte 2 "
          "is the control character 0x0a");
  }
  write_text(dir / "m" / "signals.yaml", "inputs: [\"f\xffo\"]\noutputs: [a, b]\n");
  try {
    rtmor::read_model_folder(dir / "m");
    FAIL("expected an error");
  } catch (const rtmor::InputError& e) {
    CHECK(e.where().line == 1);
    CHECK(e.message().find("byte 2 (0xff) is not part of well-formed UTF-8") != std::string::npos);
  }
}

TEST_CASE("signals.yaml: a key given twice is an error at the second, naming the first") {
  TempDir dir;
  rtmor::write_model_folder(rtmor::test::TwoMass{}.model(), dir / "m");
  // Before: the second `inputs` won in silence.
  write_text(dir / "m" / "signals.yaml", "inputs: [force]\noutputs: [a, b]\ninputs: [push]\n");
  try {
    rtmor::read_model_folder(dir / "m");
    FAIL("expected an error");
  } catch (const rtmor::InputError& e) {
    CHECK(e.where().file == (dir / "m" / "signals.yaml").string());
    CHECK(e.where().line == 3);
    CHECK(e.where().column == 1);
    CHECK(e.message() == "key 'inputs' appears twice in signals.yaml (first at line 1, column 1)");
  }
}

TEST_CASE("a folder's declared shapes are checked against each other before any is parsed") {
  TempDir dir;
  write_descriptor_folder(dir / "m");
  // An A that claims 10^8 states in a few bytes: refused on B's size at once (before: 10^8
  // default state names, 4.3 GB, 24 s, then the same message).
  write_text(dir / "m" / "A.mtx",
             "%%MatrixMarket matrix coordinate real general\n100000000 100000000 0\n");
  CHECK_THROWS_WITH_AS(rtmor::read_sparse_model_folder(dir / "m"),
                       ((dir / "m").string() + ": B is 2x1 but A is 100000000x100000000").c_str(),
                       rtmor::InputError);
  write_descriptor_folder(dir / "m");
  write_text(dir / "m" / "E.mtx", "%%MatrixMarket matrix coordinate real general\n3 3 0\n");
  CHECK_THROWS_WITH_AS(rtmor::read_sparse_model_folder(dir / "m"),
                       ((dir / "m" / "E.mtx").string() + ": E is 3x3 but A is 2x2").c_str(),
                       rtmor::InputError);
  // B is used dense: as coordinates it must still fit the element limit (here 3 elements).
  write_descriptor_folder(dir / "m");
  write_text(dir / "m" / "B.mtx", "%%MatrixMarket matrix coordinate real general\n2 2 0\n");
  write_text(dir / "m" / "C.mtx", "%%MatrixMarket matrix coordinate real general\n2 2 0\n");
  CHECK_THROWS_WITH_AS(rtmor::read_sparse_model_folder(dir / "m", 3),
                       ((dir / "m" / "B.mtx").string() +
                        ": B is 2x2, larger than the limit of 3 elements (B is held dense, also "
                        "when the file stores it as coordinates)")
                           .c_str(),
                       rtmor::InputError);
  // The dense model of a folder: n x n must fit too (the sparse reader takes larger ones).
  write_descriptor_folder(dir / "m");
  CHECK(rtmor::read_sparse_model_folder(dir / "m", 3).states() == 2);
  CHECK_THROWS_WITH_AS(rtmor::read_model_folder(dir / "m", 3),
                       ((dir / "m").string() +
                        ": the model has 2 states: as a dense model A would hold 2x2 elements, "
                        "above the limit of 3; this command needs the dense model (rtmor info, "
                        "hsv and reduce read large models sparse)")
                           .c_str(),
                       rtmor::InputError);
}

TEST_CASE("a folder without C.mtx is refused and writing replaces stale files") {
  TempDir dir;
  rtmor::SparseStateSpace descriptor;
  descriptor.A = Matrix::Identity(2, 2).sparseView();
  descriptor.E = (3.0 * Matrix::Identity(2, 2)).sparseView();
  descriptor.B = Matrix::Ones(2, 1);
  descriptor.C = Matrix::Ones(1, 2);
  descriptor.D = Matrix::Zero(1, 1);
  rtmor::fill_default_names(descriptor);
  rtmor::write_model_folder(descriptor, dir / "m");
  CHECK(std::filesystem::exists(dir / "m" / "E.mtx"));
  // A dense model written over it must not inherit the old E.
  rtmor::write_model_folder(rtmor::to_dense(descriptor), dir / "m");
  CHECK_FALSE(std::filesystem::exists(dir / "m" / "E.mtx"));
  std::filesystem::remove(dir / "m" / "C.mtx");
  CHECK_THROWS_WITH_AS(
      rtmor::read_model_folder(dir / "m"),
      ((dir / "m" / "C.mtx").string() + ": missing: a model folder needs C.mtx").c_str(),
      rtmor::InputError);
}

TEST_CASE("a folder is loaded in the form it stores: dense A without E dense, else sparse") {
  TempDir dir;
  // A dense folder (every matrix an `array`), with a time unit so that the rescaling of the
  // dense form is checked against that of the sparse one.
  rtmor::StateSpace model = rtmor::test::TwoMass{}.model();
  rtmor::write_model_folder(model, dir / "dense");
  rtmor::LoadOptions options;
  options.units.time = "ms";
  const rtmor::StoredModel stored = rtmor::load_stored_model(dir / "dense", options);
  REQUIRE(std::holds_alternative<rtmor::StateSpace>(stored));
  const rtmor::StateSpace& dense = std::get<rtmor::StateSpace>(stored);
  const rtmor::StateSpace reference =
      rtmor::to_dense(rtmor::load_sparse_model(dir / "dense", options));
  CHECK(dense.A == reference.A);
  CHECK(dense.B == reference.B);
  CHECK(dense.C == reference.C);
  CHECK(dense.D == reference.D);
  CHECK(dense.state_names == reference.state_names);
  CHECK(dense.input_names == reference.input_names);
  CHECK(dense.units.source == reference.units.source);
  CHECK(dense.provenance.sha256 == reference.provenance.sha256);
  CHECK(rtmor::state_count(stored) == model.states());
  // An E.mtx (or a coordinate A) keeps the model sparse: its E is the path's to handle.
  write_descriptor_folder(dir / "descriptor");
  const rtmor::StoredModel descriptor = rtmor::load_stored_model(dir / "descriptor");
  REQUIRE(std::holds_alternative<rtmor::SparseStateSpace>(descriptor));
  CHECK_FALSE(std::get<rtmor::SparseStateSpace>(descriptor).has_identity_E());
}
