// describe_failure (support/failure_report.hpp): each kind of exception that can reach a program's
// main becomes a message about the input or the environment and its exit code; a library's own text
// ("filesystem error: ...", "[json.exception...]", "std::bad_alloc") never stands alone, and
// "internal error" is left for true logic errors, with a request to report them.
#include <doctest/doctest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <new>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <system_error>

#include "support/errors.hpp"
#include "support/failure_report.hpp"
#include "support/temp_dir.hpp"

using rtmor::describe_failure;
using rtmor::ExitCode;
using rtmor::FailureReport;

namespace {

// The report of whatever `action` throws.
template <class Action>
FailureReport report_of(Action action, const std::string& input = "spec.yaml") {
  try {
    action();
  } catch (const std::exception& e) {
    return describe_failure(e, "finish `rtmor compile`", input);
  }
  FAIL("nothing was thrown");
  return {};
}

bool has(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

}  // namespace

TEST_CASE("describe_failure: rtmor's own errors keep their text and exit codes") {
  const auto input = report_of([] {
    throw rtmor::InputError({"m.mtx", 3, 7}, "expected a number");
  });
  CHECK(input.code == ExitCode::kInputError);
  CHECK(input.message == "error: m.mtx:3:7: expected a number");
  const auto numerical = report_of([] { throw rtmor::NumericalError("ADI did not converge"); });
  CHECK(numerical.code == ExitCode::kNumerical);
  CHECK(numerical.message == "numerical failure: ADI did not converge");
}

TEST_CASE("describe_failure: an allocation failure is 'not enough memory to ...', exit 3") {
  const auto r = report_of([] { throw std::bad_alloc(); });
  CHECK(r.code == ExitCode::kNumerical);
  CHECK(has(r.message, "error: not enough memory to finish `rtmor compile`"));
  CHECK_FALSE(has(r.message, "bad_alloc"));
  const auto length = report_of([] {
    std::vector<double> v;
    v.reserve(v.max_size() + 1);
  });
  CHECK(length.code == ExitCode::kNumerical);
  CHECK(has(length.message, "not enough memory"));
}

TEST_CASE("describe_failure: a filesystem error names the path and the OS reason, exit 2") {
  rtmor::test::TempDir dir;
  const auto file = dir / "not-a-folder";
  std::ofstream(file) << "x";
  const auto r = report_of([&] { std::filesystem::create_directories(file / "sub"); });
  CHECK(r.code == ExitCode::kInputError);
  CHECK(has(r.message, "error: " + (file / "sub").string()));
  CHECK(has(r.message, std::make_error_code(std::errc::not_a_directory).message()));
  CHECK_FALSE(has(r.message, "filesystem error"));
  const auto two = report_of([&] { std::filesystem::rename(dir / "missing", dir / "b"); });
  CHECK(two.code == ExitCode::kInputError);
  CHECK(has(two.message, (dir / "missing").string() + " -> " + (dir / "b").string()));
}

TEST_CASE("describe_failure: another system error gives the operating system's reason, exit 2") {
  const auto r = report_of([] {
    throw std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again),
                            "thread");
  });
  CHECK(r.code == ExitCode::kInputError);
  CHECK(r.message == "error: the operating system refused: " +
                         std::make_error_code(std::errc::resource_unavailable_try_again).message());
}

TEST_CASE("describe_failure: a YAML error carries the input's name, line and column, exit 2") {
  const auto r = report_of([] { YAML::Load("a: [1, 2\nb: 3\n"); }, "rig.yaml");
  CHECK(r.code == ExitCode::kInputError);
  CHECK(has(r.message, "error: rig.yaml:"));
  const auto conversion = report_of([] { YAML::Load("[1, 2]").as<std::string>(); }, "rig.yaml");
  CHECK(conversion.code == ExitCode::kInputError);
  CHECK(has(conversion.message, "error: rig.yaml:1:1: bad conversion"));
}

TEST_CASE("describe_failure: JSON of a text that is not UTF-8 is an input error, exit 2") {
  const auto r = report_of([] {
    const nlohmann::json name = std::string("force\xff");
    (void)name.dump();
  });
  CHECK(r.code == ExitCode::kInputError);
  CHECK(has(r.message, "not valid UTF-8"));
  CHECK(has(r.message, "invalid UTF-8 byte at index 5: 0xFF"));
  CHECK_FALSE(has(r.message, "[json.exception"));
  const auto parse = report_of([] {
    const auto parsed = nlohmann::json::parse("{");
    (void)parsed;
  });
  CHECK(parse.code == ExitCode::kInputError);
  CHECK(has(parse.message, "error: not valid JSON: "));
}

TEST_CASE("describe_failure: a logic error is an internal error that asks to be reported") {
  const auto r = report_of(
      [] { throw std::logic_error("emit_cpp_header needs a discrete model with states"); });
  CHECK(r.code == ExitCode::kNumerical);
  CHECK(has(r.message, "internal error: emit_cpp_header needs a discrete model with states"));
  CHECK(has(r.message, "please report"));
  const auto json_logic = report_of([] { (void)nlohmann::json::array().at(3); });
  CHECK(has(json_logic.message, "internal error: "));
}
