// `rtmor norm MODEL [--hinf] [--h2] [--hankel] [--band LO HI] [--json]`: the system norms of a
// model — ‖G‖∞ with the frequency where it peaks (over the whole axis, or a band in Hz), ‖G‖₂
// and the Hankel norm σ₁ — of the whole model when it is stable, else of its stable part with
// the marginal/unstable states set aside as `rtmor hsv` sets them aside (the whole model's H∞
// and H2 norms are then infinite, and the output says so). Without a norm flag all three are
// computed. The H∞ and H2 norms need the dense form of the model; the Hankel norm follows the
// reduction path choice, so it is also available for large sparse models.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <vector>

#include "analysis/additive_decomposition.hpp"
#include "analysis/h2_norm.hpp"
#include "analysis/hinf_norm.hpp"
#include "cli/command.hpp"
#include "cli/load_options.hpp"
#include "cli/option_checks.hpp"
#include "cli/reduction_path.hpp"
#include "io/load_model.hpp"
#include "reduce/balanced_truncation.hpp"
#include "support/errors.hpp"

namespace rtmor::cli {
namespace {

struct NormOptions {
  std::string model;
  bool hinf = false, h2 = false, hankel = false, json = false;
  std::vector<double> band_hz;  // empty, or {low, high}
  double tolerance = kDefaultHinfTolerance;
  double stability_margin = kDefaultStabilityMargin;
  LoadOptions load;
  PathOptions path;
};

struct Norms {
  Index states = 0;
  Index unstable_states = 0;  // set aside: the norms are of the stable part
  PathChoice path;
  std::optional<HinfNorm> hinf;
  std::optional<double> h2;
  std::optional<double> hankel;
  std::string h2_infinite_because;   // why ‖G_s‖₂ is infinite, when it is
  bool dense_norms_skipped = false;  // all norms asked for, on a model that takes the sparse path
};

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The stable part G_s = (A_s, B_s, C_s, D) of a dense model (D goes with it: it is the part
// that is bounded at every frequency), or the model itself when nothing is set aside.
StateSpace stable_part(const StateSpace& model, double margin, Index* set_aside) {
  const AdditiveDecomposition split =
      decompose_stable_unstable(model.A, model.B, model.C, model.D, model.is_discrete(), margin);
  *set_aside = split.Au.rows();
  if (*set_aside == 0)
    return model;
  StateSpace g = model;
  g.A = split.As;
  g.B = split.Bs;
  g.C = split.Cs;
  g.D = split.D;
  return g;
}

FrequencyBand band_in_rad_per_s(const NormOptions& o) {
  if (o.band_hz.empty())
    return {};
  if (!(o.band_hz[0] < o.band_hz[1])) {
    throw InputError({"--band"}, fmt::format("the band's low edge {:g} Hz must lie below its high "
                                             "edge {:g} Hz",
                                             o.band_hz[0], o.band_hz[1]));
  }
  return {kTwoPi * o.band_hz[0], kTwoPi * o.band_hz[1]};
}

Norms compute_norms(const NormOptions& o) {
  ReductionOptions reduction;
  reduction.stability_margin = o.stability_margin;
  apply_path_options(o.path, reduction);
  const FrequencyBand band = band_in_rad_per_s(o);
  Diagnostics diagnostics;
  const SparseStateSpace model = load_sparse_model(o.model, o.load, &diagnostics);
  print_diagnostics(diagnostics);
  const bool all = !o.hinf && !o.h2 && !o.hankel;
  Norms out;
  out.states = model.states();
  out.path = choose_reduction_path(model, reduction);
  if (out.path.sparse() && (o.hinf || o.h2)) {
    throw NumericalError(fmt::format(
        "the H-infinity and H2 norms are computed on the dense form of the model, and this one "
        "takes the sparse path ({}); give --dense to compute them anyway, or --hankel alone",
        out.path.reason));
  }
  if (all || o.hankel) {
    const HsvResult h = balanced_hsv(model, reduction);
    out.unstable_states = h.unstable_states;
    out.path = h.path;
    out.hankel = h.hsv.size() > 0 ? h.hsv(0) : 0.0;
  }
  if (out.path.sparse()) {
    out.dense_norms_skipped = true;
    return out;
  }
  if (!(all || o.hinf || o.h2))
    return out;
  const StateSpace dense = to_dense(model);
  const StateSpace g = stable_part(dense, o.stability_margin, &out.unstable_states);
  if (all || o.hinf)
    out.hinf = hinf_norm(g, band, o.tolerance);
  if (all || o.h2) {
    out.h2 = h2_norm(g);
    if (std::isinf(*out.h2))
      out.h2_infinite_because = "the model is continuous and D != 0: G(jw) does not decay";
  }
  return out;
}

double hertz(double rad_per_s) {
  return rad_per_s / kTwoPi;
}

nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

void print_json(const Norms& n, const NormOptions& o) {
  nlohmann::ordered_json out;
  out["model"] = o.model;
  out["states"] = n.states;
  out["unstable_states"] = n.unstable_states;
  out["part"] = n.unstable_states > 0 ? "stable" : "whole";
  out["path"] = n.path.name();
  if (n.hinf) {
    nlohmann::ordered_json h;
    h["value"] = number_or_null(n.hinf->value);
    h["upper"] = number_or_null(n.hinf->upper);
    h["frequency_rad_s"] = number_or_null(n.hinf->frequency);
    h["frequency_hz"] = number_or_null(hertz(n.hinf->frequency));
    h["frequency_refined"] = n.hinf->frequency_refined;
    h["tolerance"] = o.tolerance;
    h["band_hz"] =
        o.band_hz.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(o.band_hz);
    out["hinf"] = h;
  }
  if (n.h2) {
    out["h2"] = number_or_null(*n.h2);
    if (!n.h2_infinite_because.empty())
      out["h2_infinite_because"] = n.h2_infinite_because;
  }
  if (n.hankel)
    out["hankel"] = *n.hankel;
  if (n.dense_norms_skipped)
    out["skipped"] = "hinf and h2: the model takes the sparse path; --dense computes them";
  std::cout << out.dump(2) << "\n";
}

void print_text(const Norms& n, const NormOptions& o) {
  fmt::print("model            {}\n", o.model);
  fmt::print("path             {}\n", n.path.description());
  fmt::print("states           {}\n", n.states);
  if (n.unstable_states > 0) {
    fmt::print(
        "part             stable part ({} marginal/unstable states set aside, margin {:g}: "
        "the whole model's H-infinity and H2 norms are infinite)\n",
        n.unstable_states, o.stability_margin);
  }
  if (n.hinf) {
    const std::string where = std::isinf(n.hinf->frequency)
                                  ? std::string("at infinite frequency (sigma_max(D))")
                                  : fmt::format("at {:.12g} rad/s = {:.12g} Hz", n.hinf->frequency,
                                                hertz(n.hinf->frequency));
    fmt::print("hinf             {:.15g} {}{}\n", n.hinf->value, where,
               o.band_hz.empty() ? std::string()
                                 : fmt::format(" (band {:g}-{:g} Hz)", o.band_hz[0], o.band_hz[1]));
  }
  if (n.h2) {
    if (std::isinf(*n.h2))
      fmt::print("h2               infinite ({})\n", n.h2_infinite_because);
    else
      fmt::print("h2               {:.15g}\n", *n.h2);
  }
  if (n.hankel)
    fmt::print("hankel           {:.15g}\n", *n.hankel);
  if (n.dense_norms_skipped)
    fmt::print(
        "hinf, h2         not computed: the model takes the sparse path (--dense computes "
        "them)\n");
}

}  // namespace

Command add_norm_command(CLI::App& parent) {
  auto options = std::make_shared<NormOptions>();
  CLI::App* app = parent.add_subcommand(
      "norm",
      "H-infinity (with its peak frequency), H2 and Hankel norms of a model (of its stable "
      "part when it has marginal or unstable poles)");
  app->add_option("model", options->model, "Model: a MatrixMarket folder or an Adams export")
      ->required()
      ->check(non_empty("path"));
  app->add_flag("--hinf", options->hinf, "The H-infinity norm and the frequency of its peak");
  app->add_flag("--h2", options->h2, "The H2 norm (infinite for a continuous model with D != 0)");
  app->add_flag("--hankel", options->hankel, "The Hankel norm (the largest Hankel singular value)");
  app->add_option("--band", options->band_hz,
                  "Restrict the H-infinity norm to the band LO..HI, in Hz (0 <= LO < HI)")
      ->expected(2)
      ->check(finite_non_negative());
  app->add_option("--tol", options->tolerance,
                  "Relative accuracy of the H-infinity norm (its certified upper bound is "
                  "(1 + 2 tol) times the value)")
      ->capture_default_str()
      ->check(finite_positive(1e-2));
  app->add_option("--stability-margin", options->stability_margin,
                  "Poles with |Re p| <= margin*max(1,|p|) count as marginal")
      ->capture_default_str()
      ->check(finite_non_negative(1.0, UpperLimit::kExcluded));
  app->add_flag("--json", options->json, "Print the norms as JSON");
  add_path_options(app, options->path);
  add_load_options(app, options->load);
  return {app, [options] {
            const Norms n = compute_norms(*options);
            if (options->json)
              print_json(n, *options);
            else
              print_text(n, *options);
            return 0;
          }};
}

}  // namespace rtmor::cli
