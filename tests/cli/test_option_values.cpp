// Every numeric and text option of rtmor, rtmor-rig-demo, rtmor-paper-validation and
// rtmor-generate with values that mean nothing: NaN, Inf, negative, zero where it is
// meaningless, empty, absurdly large, not an integer where one is counted. Each must be exit 2
// before anything runs, with a message naming the option, the value and the accepted range
// (cli/option_checks.hpp). Each command runs under a timeout, so that a value that slips through
// into a run that never ends (`rtmor-rig-demo --duration nan` once did) fails instead of hanging.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using rtmor::test::run_command;
using rtmor::test::TempDir;

namespace {

const std::string kModel = "'" + std::string(RTMOR_SOURCE_DIR) + "/models/two_mass_chain'";
const std::string kSpec =
    "'" + std::string(RTMOR_SOURCE_DIR) + "/models/two_mass_chain/compile.yaml'";

// Longer than any of these commands takes when it refuses its options (milliseconds), far
// shorter than the runs a value slipping through would start.
constexpr int kTimeoutSeconds = 60;

struct BadValue {
  std::string arguments;  // after the program
  std::string message;    // a fragment stderr must hold
};

// Runs `program` (`name` in its messages) with each row's arguments; each must exit 2 with its
// message, in the form of the program's other errors.
void check_refused(const std::string& program, const std::string& name,
                   const std::vector<BadValue>& rows) {
  for (const BadValue& row : rows) {
    const std::string command = "'" + program + "' " + row.arguments;
    const auto r = run_command(command, kTimeoutSeconds);
    CAPTURE(command);
    CAPTURE(r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.rfind(name + ": error: ", 0) == 0);
    CHECK(r.err.find(row.message) != std::string::npos);
    // Bounds and values print shortest round-trip: no DBL_MAX in 309 digits, no "1234.000000".
    CHECK(r.err.find("179769313486231570814527") == std::string::npos);
    CHECK(r.err.find(".000000") == std::string::npos);
  }
}

}  // namespace

TEST_CASE("rtmor: NaN, Inf, negative, empty and absurd option values are exit 2, naming each") {
  check_refused(
      RTMOR_EXE, "rtmor",
      {
          // info and the shared load options
          {"info --stability-margin nan " + kModel, "--stability-margin: nan is not finite"},
          {"info --stability-margin inf " + kModel, "--stability-margin: inf is not finite"},
          {"info --stability-margin -1 " + kModel,
           "--stability-margin: -1 is out of range; expected a finite number in [0, 1)"},
          {"info --stability-margin 1 " + kModel, "expected a finite number in [0, 1)"},
          {"info --stability-margin 1e300 " + kModel, "1e300 is out of range"},
          {"info --stability-margin '' " + kModel, "--stability-margin: the value is empty"},
          {"info --stability-margin abc " + kModel, "--stability-margin: abc is not a number"},
          {"info --time-unit '' " + kModel,
           "--time-unit: the value is empty; expected a non-empty unit name"},
          {"info --length-unit '' " + kModel, "--length-unit: the value is empty"},
          {"info --time-unit xyz " + kModel,
           "--time-unit: unknown time unit 'xyz'; expected s, ms, us, min, h"},
          {"info --length-unit seconds " + kModel,
           "--length-unit: unknown length unit 'seconds'; expected m, cm, mm"},
          {"info --pinput-id 0 " + kModel,
           "--pinput-id: 0 is out of range; expected an integer in [1, 2147483647]"},
          {"info --poutput-id -3 " + kModel, "--poutput-id: -3 is out of range"},
          {"info --pinput-id 1.5 " + kModel, "--pinput-id: 1.5 is not an integer"},
          {"info --pinput-id 1e12 " + kModel, "--pinput-id: 1e12 is out of range"},
          {"info --fsave-order '' " + kModel, "--fsave-order"},
          {"info ''", "the value is empty; expected a non-empty path"},
          // hsv, with the path and ADI options
          {"hsv --stability-margin nan " + kModel, "--stability-margin: nan is not finite"},
          {"hsv --adi-tol nan " + kModel, "--adi-tol: nan is not finite"},
          {"hsv --adi-tol 0 " + kModel,
           "--adi-tol: 0 is out of range; expected a finite number in (0, 1)"},
          {"hsv --adi-tol 1 " + kModel, "--adi-tol: 1 is out of range"},
          {"hsv --adi-tol 1e-400 " + kModel, "--adi-tol: 1e-400 is out of range"},
          {"hsv --adi-max-iterations 1e12 " + kModel,
           "--adi-max-iterations: 1e12 is out of range; expected an integer in [1, 100000]"},
          {"hsv --adi-max-iterations 0 " + kModel, "--adi-max-iterations: 0 is out of range"},
          {"hsv --adi-max-iterations nan " + kModel, "--adi-max-iterations: nan is not an integer"},
          {"hsv --adi-max-iterations 99999999999999999999 " + kModel, "is out of range"},
          {"hsv --sparse-above -1 " + kModel,
           "--sparse-above: -1 is out of range; expected an integer in [0, 1000000000]"},
          {"hsv --sparse-above 1e30 " + kModel, "--sparse-above: 1e30 is out of range"},
          {"hsv --shifts '' " + kModel, "--shifts"},
          // reduce
          {"reduce --order nan -o x " + kModel, "--order: nan is not an integer"},
          {"reduce --order -1 -o x " + kModel, "--order: -1 is out of range"},
          {"reduce --order 2.5 -o x " + kModel, "--order: 2.5 is not an integer"},
          {"reduce --order 1e12 -o x " + kModel, "--order: 1e12 is out of range"},
          {"reduce --hsv-tol nan -o x " + kModel, "--hsv-tol: nan is not finite"},
          {"reduce --order 2 --method xx -o x " + kModel,
           "--method: 'xx' is not a method; expected one of sr, bfsr, spa"},
          {"reduce --hsv-tol -0.1 -o x " + kModel, "--hsv-tol: -0.1 is out of range"},
          {"reduce --error-budget nan -o x " + kModel, "--error-budget: nan is not finite"},
          {"reduce --error-budget inf -o x " + kModel,
           "--error-budget: inf is not finite; expected a finite number >= 0"},
          {"reduce --error-budget -1 -o x " + kModel, "--error-budget: -1 is out of range"},
          {"reduce --order 2 --stability-margin nan -o x " + kModel,
           "--stability-margin: nan is not finite"},
          {"reduce --order 2 -o '' " + kModel, "--output: the value is empty"},
          // discretize
          {"discretize --sample-time nan -o x " + kModel, "--sample-time: nan is not finite"},
          {"discretize --sample-time inf -o x " + kModel, "--sample-time: inf is not finite"},
          {"discretize --sample-time 0 -o x " + kModel,
           "--sample-time: 0 is out of range; expected a finite number in (0, 1000000]"},
          {"discretize --sample-time -1e-3 -o x " + kModel, "--sample-time: -1e-3 is out of range"},
          {"discretize --sample-time 1e300 -o x " + kModel, "--sample-time: 1e300 is out of range"},
          {"discretize --sample-time '' -o x " + kModel, "--sample-time: the value is empty"},
          {"discretize --sample-time 1e-3 --method prewarp --prewarp-hz nan -o x " + kModel,
           "--prewarp-hz: nan is not finite; expected a finite number > 0"},
          {"discretize --sample-time 1e-3 --method prewarp --prewarp-hz 0 -o x " + kModel,
           "--prewarp-hz: 0 is out of range"},
          {"discretize --sample-time 1e-3 --method '' -o x " + kModel, "--method"},
          {"discretize --sample-time 1e-3 -o '' " + kModel, "--output: the value is empty"},
          // convert, compile, compare
          {"convert -o '' " + kModel, "--output: the value is empty"},
          {"convert --to '' -o x " + kModel, "--to"},
          {"compile -o '' " + kSpec, "--output: the value is empty"},
          {"compile ''", "the value is empty; expected a non-empty file name"},
          {"compare --json '' " + kSpec, "--json: the value is empty"},
          {"compare --report '' " + kSpec, "--report: the value is empty"},
      });
}

TEST_CASE("rtmor-rig-demo: bad option values are exit 2 at once, --duration nan does not run") {
  TempDir dir;
  const std::string summary = "'" + (dir / "s.json").string() + "'";
  check_refused(
      RTMOR_RIG_DEMO_EXE, "rtmor-rig-demo",
      {
          {"--duration nan --summary " + summary,
           "--duration: nan is not finite; expected a finite number in [0, 1000000]"},
          {"--duration inf", "--duration: inf is not finite"},
          {"--duration -1", "--duration: -1 is out of range"},
          {"--duration 1e30", "--duration: 1e30 is out of range"},
          {"--duration ''", "--duration: the value is empty"},
          {"--rate nan", "--rate: nan is not finite; expected a finite number in (0, 100000]"},
          {"--rate ''", "--rate: the value is empty"},
          {"--rate 0", "--rate: 0 is out of range"},
          {"--rate -5000", "--rate: -5000 is out of range"},
          {"--rate 1e300", "--rate: 1e300 is out of range"},
          {"--rate 1234 --duration 0",
           "compiled for 1000, 2000, 5000 and 10000 Hz; got 1234"},  // not 1234.000000
          {"--controller ''", "--controller"},
          {"--realtime ''", "--realtime"},
          {"--inject ''", "--inject: the value is empty"},
          {"--duration 0 --inject overrun:1:1e12",
           "'1e12' in 'overrun:1:1e12' is not an integer in [0, 1000000]"},
          {"--duration 0 --inject overrun:1:99999999999", "is not an integer in [0, 1000000]"},
          {"--duration 0 --inject nan:-1", "'-1' in 'nan:-1' is not a non-negative integer"},
          {"--log ''", "--log: the value is empty"},
          {"--summary ''", "--summary: the value is empty"},
          {"--rig ''", "--rig: the value is empty"},
      });
  CHECK_FALSE(std::filesystem::exists(dir / "s.json"));
}

TEST_CASE("rtmor-rig-demo: a rig YAML range message prints DBL_MAX in shortest form") {
  TempDir dir;
  {
    std::ofstream rig(dir / "rig.yaml");
    rig << "limits:\n  max_command_a: -1\n";
  }
  const auto r = run_command(
      std::string("'") + RTMOR_RIG_DEMO_EXE + "' --rig '" + (dir / "rig.yaml").string() + "'",
      kTimeoutSeconds);
  CAPTURE(r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("'limits.max_command_a' must be in [0, 1.7976931348623157e+308], got -1") !=
        std::string::npos);
}

TEST_CASE("rtmor-paper-validation: bad option values are exit 2 before any run") {
  check_refused(RTMOR_PAPER_VALIDATION_EXE, "rtmor-paper-validation",
                {
                    {"--step-seconds nan",
                     "--step-seconds: nan is not finite; expected a finite number in (0, 3600]"},
                    {"--step-seconds 0", "--step-seconds: 0 is out of range"},
                    {"--step-seconds 1e30", "--step-seconds: 1e30 is out of range"},
                    {"--runup-seconds -1", "--runup-seconds: -1 is out of range"},
                    {"--fraction nan", "--fraction: nan is not finite"},
                    {"--fraction 0", "--fraction: 0 is out of range"},
                    {"--fraction 2", "--fraction: 2 is out of range"},
                    {"--force-gain inf", "--force-gain: inf is not finite"},
                    {"--friction nan", "--friction: nan is not finite"},
                    {"--pid-limit -0.01", "--pid-limit: -0.01 is out of range"},
                    {"--gains ''", "--gains"},
                    {"--figures ''", "--figures: the value is empty"},
                    {"--figures-khz 7", "--figures-khz"},
                    {"--step-secs 1", "--step-secs"},  // unknown options are not ignored
                });
}

TEST_CASE("rtmor-generate: bad lattice options are exit 2 before anything is written") {
  TempDir dir;
  const std::string out = "'" + (dir / "lattice").string() + "'";
  check_refused(
      RTMOR_GENERATE_EXE, "rtmor-generate",
      {
          {out + " --nx 0", "--nx: 0 is out of range; expected an integer in [1, 10000000]"},
          {out + " --nx 1e12", "--nx: 1e12 is out of range"},
          {out + " --ny nan", "--ny: nan is not an integer"},
          {out + " --nx 100000 --ny 100000",
           "--nx 100000 --ny 100000: 10000000000 nodes; expected at most 10000000"},
          {out + " --mass nan", "--mass: nan is not finite"},
          {out + " --mass 0", "--mass: 0 is out of range"},
          {out + " --stiffness inf", "--stiffness: inf is not finite"},
          {out + " --ground-stiffness -1", "--ground-stiffness: -1 is out of range"},
          {out + " --alpha -1", "--alpha: -1 is out of range"},
          {out + " --beta nan", "--beta: nan is not finite"},
          {out + " --mass-gradient inf", "--mass-gradient: inf is not finite"},
          {out + " --inputs 0", "--inputs: 0 is out of range"},
          {out + " --outputs 1.5", "--outputs: 1.5 is not an integer"},
          {"''", "the value is empty; expected a non-empty folder name"},
      });
  CHECK_FALSE(std::filesystem::exists(dir / "lattice"));
}
