// rtmor-generate: writes a generated lattice model (model/lattice_model.hpp) as a MatrixMarket
// model folder (io/model_folder.hpp), for tests and benchmarks of the sparse path.
//
//   rtmor-generate OUT_FOLDER [--kind structural|heat] [--nx 100] [--ny 100] [--mass 1]
//       [--mass-gradient 0.5] [--stiffness 1e4] [--ground-stiffness 1e2] [--alpha 0.5]
//       [--beta 1e-4] [--inputs 1] [--outputs 1] [--bodies 1] [--negative-springs 0]
//       [--negative-stiffness 1]
//
// States: 2·nx·ny (structural) or nx·ny (heat); e.g. --nx 1000 --ny 500 gives n = 10^6.
// `--ground-stiffness 0 --bodies K` makes K free-floating strips (K rigid-body modes), and
// `--negative-springs N` turns N of them into exactly N unstable poles (model/lattice_model.hpp).
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include "cli/option_checks.hpp"
#include "io/model_folder.hpp"
#include "model/lattice_model.hpp"
#include "support/allocator.hpp"
#include "support/errors.hpp"
#include "support/failure_report.hpp"

namespace {

// The largest lattice accepted, nx * ny nodes: 2e7 states of the structural form, twenty times
// the largest model of docs/performance.md; beyond it only the memory would tell.
constexpr long long kMaxNodes = 10000000;

}  // namespace

int main(int argc, char** argv) {
  rtmor::keep_freed_memory_for_reuse();
  using rtmor::cli::finite_non_negative, rtmor::cli::finite_positive, rtmor::cli::integer_in,
      rtmor::cli::non_empty;
  CLI::App app{"Writes a damped mass-spring (or heat) lattice model as MatrixMarket files"};
  rtmor::cli::report_usage_errors_as(app, "rtmor-generate");
  rtmor::LatticeParameters p;
  std::string folder;
  std::string kind = "structural";
  app.add_option("folder", folder, "output model folder (written atomically)")
      ->required()
      ->check(non_empty("folder name"));
  app.add_option("--kind", kind, "structural (E = diag(I, M), A = [0 I; -K -D]) or heat")
      ->check(CLI::IsMember({"structural", "heat"}));
  app.add_option("--nx", p.nx, "nodes per row")
      ->capture_default_str()
      ->check(integer_in(1, kMaxNodes));
  app.add_option("--ny", p.ny, "nodes per column")
      ->capture_default_str()
      ->check(integer_in(1, kMaxNodes));
  app.add_option("--mass", p.mass, "node mass m")->capture_default_str()->check(finite_positive());
  app.add_option("--mass-gradient", p.mass_gradient, "mass grows by this fraction along x")
      ->capture_default_str()
      ->check(finite_non_negative());
  app.add_option("--stiffness", p.stiffness, "neighbour spring k")
      ->capture_default_str()
      ->check(finite_non_negative());
  app.add_option("--ground-stiffness", p.ground_stiffness,
                 "spring to ground k0 (0: free-floating, one rigid-body mode per lattice)")
      ->capture_default_str()
      ->check(finite_non_negative());
  app.add_option("--alpha", p.alpha, "Rayleigh damping D = alpha M + beta K")
      ->capture_default_str()
      ->check(finite_non_negative());
  app.add_option("--beta", p.beta, "Rayleigh damping D = alpha M + beta K")
      ->capture_default_str()
      ->check(finite_non_negative());
  app.add_option("--inputs", p.inputs, "force inputs")
      ->capture_default_str()
      ->check(integer_in(1, kMaxNodes));
  app.add_option("--outputs", p.outputs, "displacement outputs")
      ->capture_default_str()
      ->check(integer_in(1, kMaxNodes));
  app.add_option("--bodies", p.bodies,
                 "cut the lattice into this many strips along x, not joined to each other (with "
                 "--ground-stiffness 0: that many rigid-body modes)")
      ->capture_default_str()
      ->check(integer_in(1, kMaxNodes));
  app.add_option("--negative-springs", p.negative_springs,
                 "springs of stiffness -c to ground, at the middle of the first N bodies (needs "
                 "--ground-stiffness 0; structural: --alpha > 0): exactly N unstable poles")
      ->capture_default_str()
      ->check(integer_in(0, kMaxNodes));
  app.add_option("--negative-stiffness", p.negative_stiffness,
                 "c of the negative springs (unstable pole about c/M_body, heat, or "
                 "c/(alpha M_body), structural)")
      ->capture_default_str()
      ->check(finite_positive());
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // help, or the usage error (CLI11's own codes are not ours)
    return code == 0 ? 0 : static_cast<int>(rtmor::ExitCode::kInputError);
  }
  p.kind = kind == "heat" ? rtmor::LatticeKind::kHeat : rtmor::LatticeKind::kStructural;
  if (p.nx * p.ny > kMaxNodes) {
    fmt::print(stderr, "rtmor-generate: error: --nx {} --ny {}: {} nodes; expected at most {}\n",
               p.nx, p.ny, p.nx * p.ny, kMaxNodes);
    return static_cast<int>(rtmor::ExitCode::kInputError);
  }
  try {
    const rtmor::SparseStateSpace model = rtmor::lattice_model(p);
    rtmor::write_model_folder(model, folder);
    fmt::print("{}: n = {}, nnz(A) = {}, nnz(E) = {}, m = {}, p = {}\n", folder, model.states(),
               model.A.nonZeros(), model.E.nonZeros(), model.inputs(), model.outputs());
  } catch (const std::exception& e) {
    const rtmor::FailureReport report =
        rtmor::describe_failure(e, "generate the lattice model", folder);
    fmt::print(stderr, "rtmor-generate: {}\n", report.message);
    return static_cast<int>(report.code);
  }
  return 0;
}
