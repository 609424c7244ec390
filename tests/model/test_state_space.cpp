#include <doctest/doctest.h>

#include <limits>

#include "model/state_space.hpp"
#include "support/errors.hpp"
#include "support/two_mass.hpp"

using rtmor::InputError;
using rtmor::Matrix;
using rtmor::StateSpace;

namespace {

std::string validation_error(const StateSpace& model) {
  try {
    rtmor::validate(model, "model.m");
  } catch (const InputError& e) {
    return e.what();
  }
  return "valid";
}

}  // namespace

TEST_CASE("a consistent model is valid and gets default names") {
  StateSpace s = rtmor::test::TwoMass{}.model();
  s.state_names.clear();
  s.input_names.clear();
  s.output_names.clear();
  rtmor::fill_default_names(s);
  CHECK(s.state_names == std::vector<std::string>{"x1", "x2", "x3", "x4"});
  CHECK(s.input_names == std::vector<std::string>{"u1"});
  CHECK(s.output_names == std::vector<std::string>{"y1", "y2"});
  CHECK(validation_error(s) == "valid");
}

TEST_CASE("shape errors name the first inconsistent matrix with both shapes") {
  const StateSpace good = rtmor::test::TwoMass{}.model();
  StateSpace s = good;
  s.B = Matrix::Zero(3, 1);
  CHECK(validation_error(s) == "model.m: B is 3x1 but A is 4x4");
  s = good;
  s.A = Matrix::Zero(4, 3);
  CHECK(validation_error(s) == "model.m: A is 4x3 but must be square");
  s = good;
  s.C = Matrix::Zero(2, 5);
  CHECK(validation_error(s) == "model.m: C is 2x5 but A is 4x4");
  s = good;
  s.D = Matrix::Zero(1, 1);
  CHECK(validation_error(s) == "model.m: D is 1x1 but C is 2x4 and B is 4x1 (D must be 2x1)");
  s = good;
  s.A = Matrix(0, 0);
  s.B = Matrix(0, 1);
  s.C = Matrix(2, 0);
  CHECK(validation_error(s) == "model.m: A is empty; a model needs at least one state");
}

TEST_CASE("non-finite values are named by matrix and 1-based element") {
  StateSpace s = rtmor::test::TwoMass{}.model();
  s.A(2, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK(validation_error(s) == "model.m: A(3,2) is NaN");
  s = rtmor::test::TwoMass{}.model();
  s.D(1, 0) = -std::numeric_limits<double>::infinity();
  CHECK(validation_error(s) == "model.m: D(2,1) is -Inf");
  s = rtmor::test::TwoMass{}.model();
  s.C(0, 3) = std::numeric_limits<double>::infinity();
  CHECK(validation_error(s) == "model.m: C(1,4) is Inf");
}

TEST_CASE("names must match the dimensions and be unique") {
  StateSpace s = rtmor::test::TwoMass{}.model();
  s.output_names = {"x1"};
  CHECK(validation_error(s) == "model.m: 1 output names for 2 outputs");
  s = rtmor::test::TwoMass{}.model();
  s.output_names = {"x", "x"};
  CHECK(validation_error(s) == "model.m: output name 'x' appears twice");
  s = rtmor::test::TwoMass{}.model();
  s.input_names = {""};
  CHECK(validation_error(s) == "model.m: an input name is empty");
}

TEST_CASE("names must be UTF-8 text without control characters") {
  // Issue 17: such names reached JSON (an internal nlohmann error), MATLAB scripts that do not
  // parse, and generated comments; they are refused when the model is loaded.
  StateSpace s = rtmor::test::TwoMass{}.model();
  s.input_names = {"f\xffo"};
  CHECK(validation_error(s) ==
        "model.m: input name 1 ('f\\xffo') is not UTF-8 text without control characters: byte 2 "
        "(0xff) is not part of well-formed UTF-8");
  s = rtmor::test::TwoMass{}.model();
  s.output_names[1] = "y\nz";
  CHECK(validation_error(s) ==
        "model.m: output name 2 ('y\\x0az') is not UTF-8 text without control characters: byte 2 "
        "is the control character 0x0a");
  s = rtmor::test::TwoMass{}.model();
  s.state_names[3] = "v\xed\xa0\x80";  // a UTF-16 surrogate encoded as UTF-8
  CHECK(validation_error(s).find("model.m: state name 4 ('v\\xed\\xa0\\x80')") == 0);
  s = rtmor::test::TwoMass{}.model();
  s.input_names = {
      "F\xc3\xbc\xc3\x9f"
      "e ?\?/ \\ \"x\""};  // UTF-8, trigraphs, quotes: fine
  CHECK(validation_error(s) == "valid");
}

TEST_CASE("the sample time must be finite and non-negative") {
  StateSpace s = rtmor::test::TwoMass{}.model();
  s.sample_time = -1e-3;
  CHECK(validation_error(s).find("sample time is -0.001 but must be") != std::string::npos);
}

TEST_CASE("sparse descriptor models are validated too, E included") {
  rtmor::SparseStateSpace s;
  s.A = Matrix::Identity(3, 3).sparseView();
  s.E = Matrix::Identity(2, 2).sparseView();
  s.B = Matrix::Zero(3, 1);
  s.C = Matrix::Zero(1, 3);
  s.D = Matrix::Zero(1, 1);
  rtmor::fill_default_names(s);
  try {
    rtmor::validate(s, "f");
    FAIL("expected an error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "f: E is 2x2 but A is 3x3");
  }
  s.E = (2.0 * Matrix::Identity(3, 3)).sparseView();
  CHECK_NOTHROW(rtmor::validate(s, "f"));
  s.B = Matrix::Ones(3, 1);
  const StateSpace dense = rtmor::to_dense(s);
  CHECK(dense.A.isApprox(0.5 * Matrix::Identity(3, 3)));
  CHECK(dense.B.isApprox(Matrix::Constant(3, 1, 0.5)));
}
