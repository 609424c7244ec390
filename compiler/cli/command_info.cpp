// `rtmor info MODEL [--json] [--stability-margin A]`: what a model is, before anything is done
// with it.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "analysis/model_summary.hpp"
#include "cli/command.hpp"
#include "cli/load_options.hpp"
#include "cli/option_checks.hpp"
#include "io/load_model.hpp"
#include "model/identifiers.hpp"

namespace rtmor::cli {
namespace {

struct InfoOptions {
  std::string model;
  bool json = false;
  double stability_margin = kDefaultStabilityMargin;
  LoadOptions load;
};

nlohmann::ordered_json matrix_json(const Matrix& m) {
  auto rows = nlohmann::ordered_json::array();
  for (Index i = 0; i < m.rows(); ++i) {
    auto row = nlohmann::ordered_json::array();
    for (Index j = 0; j < m.cols(); ++j)
      row.push_back(m(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

// Each signal's unit, null when unknown (`key`: "unit", "dimension" or "origin").
nlohmann::ordered_json units_json(const std::vector<SignalUnit>& units, const std::string& key) {
  auto out = nlohmann::ordered_json::array();
  for (const auto& u : units) {
    const std::string value = key == "unit"        ? u.unit
                              : key == "dimension" ? dimension_of(u)
                                                   : u.origin;
    out.push_back(value.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(value));
  }
  return out;
}

nlohmann::ordered_json summary_json(const ModelSummary& s) {
  nlohmann::ordered_json out;
  out["states"] = s.states;
  out["inputs"] = s.inputs;
  out["outputs"] = s.outputs;
  out["input_names"] = s.input_names;
  out["output_names"] = s.output_names;
  out["state_names"] = s.state_names;
  out["input_units"] = units_json(s.input_units, "unit");
  out["output_units"] = units_json(s.output_units, "unit");
  out["input_dimensions"] = units_json(s.input_units, "dimension");
  out["output_dimensions"] = units_json(s.output_units, "dimension");
  out["input_unit_origins"] = units_json(s.input_units, "origin");
  out["output_unit_origins"] = units_json(s.output_units, "origin");
  out["sample_time"] = s.sample_time;
  out["format"] = s.provenance.format;
  out["source"] = s.provenance.source_path;
  out["sha256"] = s.provenance.sha256;
  out["units"] = {{"time", s.units.time}, {"length", s.units.length}, {"source", s.units.source}};
  out["stability_margin"] = s.stability_margin;
  if (s.poles) {
    out["poles"] = {{"stable", s.poles->stable},
                    {"marginal", s.poles->marginal},
                    {"unstable", s.poles->unstable},
                    {"at_origin", s.poles_at_origin},
                    {"round_off_radius", s.round_off_radius}};
  } else {
    out["poles"] = nullptr;
  }
  auto modes = nlohmann::ordered_json::array();
  for (const auto& mode : s.lowest_modes) {
    modes.push_back({{"freq_hz", mode.freq_hz}, {"damping", mode.damping}});
  }
  out["modes"] = std::move(modes);
  out["dc_gain"] = s.dc_gain ? matrix_json(*s.dc_gain) : nlohmann::ordered_json(nullptr);
  return out;
}

// The first names, each with its unit in brackets ("tub_disp [m]", "y2 [unit unknown]").
std::string short_names(const std::vector<std::string>& names,
                        const std::vector<SignalUnit>& units) {
  constexpr std::size_t kShown = 8;
  std::vector<std::string> head;
  for (std::size_t i = 0; i < names.size() && i < kShown; ++i) {
    const SignalUnit unit = signal_unit(units, i);
    head.push_back(fmt::format("{} [{}]", names[i], unit.known() ? unit.unit : "unit unknown"));
  }
  if (names.size() <= kShown)
    return fmt::format("{}", fmt::join(head, ", "));
  return fmt::format("{}, ... ({} more)", fmt::join(head, ", "), names.size() - kShown);
}

// G(0) as a table: a row per output, a column per input, each labelled with its name, so that
// the entry of an output and an input can be read off without counting.
void print_dc_gain(const Matrix& gain, const std::vector<std::string>& inputs,
                   const std::vector<std::string>& outputs) {
  const auto name = [](const std::vector<std::string>& names, Index i) {
    return printable_name(names[static_cast<std::size_t>(i)]);
  };
  std::size_t label = std::string_view("output \\ input").size();
  for (Index i = 0; i < gain.rows(); ++i)
    label = std::max(label, name(outputs, i).size());
  std::vector<std::size_t> width;
  std::string line = fmt::format("dc gain      {:<{}}", "output \\ input", label);
  for (Index j = 0; j < gain.cols(); ++j) {
    width.push_back(std::max<std::size_t>(14, name(inputs, j).size() + 2));
    line += fmt::format("{:>{}}", name(inputs, j), width.back());
  }
  fmt::print("{}\n", line);
  for (Index i = 0; i < gain.rows(); ++i) {
    line = fmt::format("             {:<{}}", name(outputs, i), label);
    for (Index j = 0; j < gain.cols(); ++j)
      line += fmt::format("{:>{}.6g}", gain(i, j), width[static_cast<std::size_t>(j)]);
    fmt::print("{}\n", line);
  }
}

void print_text(const ModelSummary& s) {
  fmt::print("model        {}\n", s.provenance.source_path);
  fmt::print("format       {}\n", s.provenance.format);
  fmt::print("sha256       {}\n", s.provenance.sha256);
  fmt::print("states       {}\n", s.states);
  fmt::print("inputs       {}  ({})\n", s.inputs, short_names(s.input_names, s.input_units));
  fmt::print("outputs      {}  ({})\n", s.outputs, short_names(s.output_names, s.output_units));
  if (s.sample_time > 0.0) {
    fmt::print("sample time  {} s (discrete, {:.6g} Hz)\n", s.sample_time, 1.0 / s.sample_time);
  } else {
    fmt::print("sample time  continuous\n");
  }
  fmt::print("units        time {}, length {} ({})\n", s.units.time, s.units.length,
             s.units.source);
  if (s.poles) {
    fmt::print("poles        {} stable, {} marginal, {} unstable (margin {:g})\n", s.poles->stable,
               s.poles->marginal, s.poles->unstable, s.stability_margin);
    if (s.poles_at_origin > 0) {
      fmt::print(
          "             {} at the origin (rigid-body modes or integrators: |p| <= {:.3g}, "
          "100*sqrt(eps*|A|) of the balanced A)\n",
          s.poles_at_origin, s.round_off_radius);
    }
    fmt::print("modes        {} lowest:\n", s.lowest_modes.size());
    fmt::print("             {:>4} {:>14} {:>12}\n", "#", "freq [Hz]", "damping");
    for (std::size_t i = 0; i < s.lowest_modes.size(); ++i) {
      fmt::print("             {:>4} {:>14.6g} {:>12.6g}\n", i + 1, s.lowest_modes[i].freq_hz,
                 s.lowest_modes[i].damping);
    }
  } else {
    fmt::print("poles        not computed: {} states is beyond the dense eigensolver's range\n",
               s.states);
  }
  if (s.dc_gain && s.dc_gain->size() == 0) {
    fmt::print("dc gain      {}x{} (no {})\n", s.dc_gain->rows(), s.dc_gain->cols(),
               s.inputs == 0 ? "inputs" : "outputs");
  } else if (s.dc_gain) {
    print_dc_gain(*s.dc_gain, s.input_names, s.output_names);
  } else {
    fmt::print("dc gain      none (pole at {})\n", s.sample_time > 0.0 ? "z = 1" : "s = 0");
  }
}

}  // namespace

Command add_info_command(CLI::App& parent) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* app = parent.add_subcommand("info",
                                        "Describe a model: sizes, names, poles, modes, "
                                        "DC gain");
  app->add_option("model", options->model, "Model: a MatrixMarket folder or an Adams export")
      ->required()
      ->check(non_empty("path"));
  app->add_flag("--json", options->json, "Print one JSON object instead of text");
  app->add_option("--stability-margin", options->stability_margin,
                  "Poles with |Re p| <= margin*max(1,|p|) count as marginal")
      ->capture_default_str()
      ->check(finite_non_negative(1.0, UpperLimit::kExcluded));
  add_load_options(app, options->load);
  return {app, [options] {
            SummaryOptions summary_options;
            summary_options.stability_margin = options->stability_margin;
            Diagnostics diagnostics;
            const SparseStateSpace model =
                load_sparse_model(options->model, options->load, &diagnostics);
            print_diagnostics(diagnostics);
            const ModelSummary summary = summarize(model, summary_options);
            if (options->json) {
              std::cout << summary_json(summary).dump(2) << "\n";
            } else {
              print_text(summary);
            }
            return 0;
          }};
}

}  // namespace rtmor::cli
