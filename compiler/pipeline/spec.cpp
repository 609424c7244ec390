#include "pipeline/spec.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "emit/generated_identifiers.hpp"
#include "io/number_token.hpp"
#include "io/yaml_mapping.hpp"
#include "model/identifiers.hpp"
#include "support/file_io.hpp"

namespace rtmor {
namespace {

class SpecReader {
 public:
  explicit SpecReader(std::string file) : file_(std::move(file)) {}

  SourceLocation at(const YAML::Node& node) const { return yaml_location(file_, node.Mark()); }
  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    throw InputError(at(node), message);
  }

  // One key of a mapping: its name and what to do with its value.
  struct Key {
    std::string name;
    std::function<void(const YAML::Node&)> read;
  };

  // Reads every entry of `node` (a mapping called `what`) with the matching key's reader;
  // unknown and repeated keys are errors.
  void mapping(const YAML::Node& node, const std::string& what, const std::vector<Key>& keys) {
    std::string allowed;
    for (const auto& key : keys)
      allowed += (allowed.empty() ? "" : ", ") + key.name;
    if (!node.IsMap())
      fail(node, fmt::format("{} must be a mapping with the keys {}", what, allowed));
    check_unique_keys(node, file_, what);
    for (const auto& entry : node) {
      const std::string name = entry.first.Scalar();
      const auto key =
          std::find_if(keys.begin(), keys.end(), [&](const Key& k) { return k.name == name; });
      if (key == keys.end())
        fail(entry.first,
             fmt::format("unknown key '{}' in {}; expected one of: {}", name, what, allowed));
      key->read(entry.second);
    }
  }

  std::string text(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar() || node.Scalar().empty())
      fail(node, fmt::format("'{}' must be a non-empty text", key));
    return node.Scalar();
  }
  double number(const YAML::Node& node, const std::string& key) const {
    const auto value = node.IsScalar() ? parse_real_token(node.Scalar()) : std::nullopt;
    if (!value || !std::isfinite(*value))
      fail(node, fmt::format("'{}' must be a finite number", key));
    return *value;
  }
  bool boolean(const YAML::Node& node, const std::string& key) const {
    const std::string value = node.IsScalar() ? node.Scalar() : std::string();
    if (value == "true")
      return true;
    if (value == "false")
      return false;
    fail(node, fmt::format("'{}' must be true or false", key));
  }
  double positive(const YAML::Node& node, const std::string& key) const {
    const double value = number(node, key);
    if (!(value > 0.0))
      fail(node, fmt::format("'{}' must be > 0, got {}", key, value));
    return value;
  }
  long long whole(const YAML::Node& node, const std::string& key) const {
    const auto value = node.IsScalar() ? parse_integer_token(node.Scalar()) : std::nullopt;
    if (!value)
      fail(node, fmt::format("'{}' must be a whole number", key));
    return *value;
  }
  Index count(const YAML::Node& node, const std::string& key) const {
    const auto value = node.IsScalar() ? parse_integer_token(node.Scalar()) : std::nullopt;
    if (!value || *value < 1)
      fail(node, fmt::format("'{}' must be a whole number >= 1", key));
    return static_cast<Index>(*value);
  }
  std::vector<std::string> names(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() == 0)
      fail(node, fmt::format("'{}' must be a non-empty list of names, e.g. [a, b]", key));
    std::vector<std::string> out;
    for (const auto& item : node) {
      if (!item.IsScalar())
        fail(item, fmt::format("each entry of '{}' must be a name", key));
      if (std::find(out.begin(), out.end(), item.Scalar()) != out.end())
        fail(item, fmt::format("'{}' lists '{}' twice", key, item.Scalar()));
      out.push_back(item.Scalar());
    }
    return out;
  }

 private:
  std::string file_;
};

constexpr std::pair<const char*, SignalKind> kSignalKinds[] = {
    {"step", SignalKind::kStep},
    {"impulse", SignalKind::kImpulse},
    {"chirp", SignalKind::kChirp},
    {"noise", SignalKind::kNoise},
};

// Upper limits of the count-like keys of verify (docs/spec.md): a typo such as 1e8 points or a
// duration of 2e6 s must fail at its key, not after gigabytes of responses.
constexpr Index kMaxFrequencyPoints = 100000;
constexpr long long kMaxVerifySamples = 10000000;

std::string joined(const std::vector<std::string>& names) {
  std::string out = "[";
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i ? ", " : "") + names[i];
  return out + "]";
}

}  // namespace

CompileSpec load_compile_spec(const std::filesystem::path& file) {
  const std::string bytes = read_file_bytes(file);
  const std::string where = file.string();
  SpecReader in(where);
  YAML::Node root;
  try {
    root = YAML::Load(bytes);
  } catch (const YAML::Exception& e) {
    throw InputError(yaml_location(where, e.mark), "not valid YAML: " + e.msg);
  }
  const std::filesystem::path base = file.parent_path();
  CompileSpec spec;
  spec.file = file;
  spec.dir = base.empty() ? "." : base;
  bool has_model = false, has_emit_name = false;

  // Read as given; their ranges are the reduction's own check (reduce/reduction_options.hpp),
  // pointed at the keys' places in this file.
  ReductionOptionSources& sources = spec.reduce_sources;
  const std::vector<SpecReader::Key> reduce_keys = {
      {"method",
       [&](const YAML::Node& v) {
         const std::string name = in.text(v, "reduce.method");
         const std::optional<TruncationMethod> method = truncation_method_named(name);
         if (!method)
           in.fail(v, fmt::format("reduce.method must be one of {}, got '{}'",
                                  kTruncationMethodNames, name));
         spec.reduce->method = *method;
         sources.method = in.at(v);
       }},
      {"order",
       [&](const YAML::Node& v) {
         spec.reduce->order = in.whole(v, "reduce.order");
         sources.order = in.at(v);
       }},
      {"error_budget",
       [&](const YAML::Node& v) {
         spec.reduce->error_budget = in.number(v, "reduce.error_budget");
         sources.error_budget = in.at(v);
       }},
      {"hsv_tol",
       [&](const YAML::Node& v) {
         spec.reduce->hsv_tolerance = in.number(v, "reduce.hsv_tol");
         sources.hsv_tolerance = in.at(v);
       }},
      {"stability_margin",
       [&](const YAML::Node& v) {
         spec.reduce->stability_margin = in.number(v, "reduce.stability_margin");
         spec.reduce->stability_margin_given = true;
         sources.stability_margin = in.at(v);
       }},
      {"stability_boundary",
       [&](const YAML::Node& v) {
         // With stability_margin as well: refused at this key by check_reduction_options.
         spec.reduce->stability_boundary = in.number(v, "reduce.stability_boundary");
         sources.stability_boundary = in.at(v);
       }},
      {"band_hz",
       [&](const YAML::Node& v) {
         // [low, high], or a list of such bands: [[low, high], [low, high]].
         const auto band = [&](const YAML::Node& b, const std::string& key) {
           if (!b.IsSequence() || b.size() != 2 || !b[0].IsScalar())
             in.fail(b, fmt::format("'{}' must be a band [low, high] in Hz, or a list of bands "
                                    "[[low, high], ...]",
                                    key));
           const double low = in.number(b[0], key + "[0]"), high = in.number(b[1], key + "[1]");
           spec.reduce->bands.push_back({2 * std::numbers::pi * low, 2 * std::numbers::pi * high});
         };
         if (v.IsSequence() && v.size() > 0 && v[0].IsSequence()) {
           for (std::size_t i = 0; i < v.size(); ++i)
             band(v[i], fmt::format("reduce.band_hz[{}]", i));
         } else {
           band(v, "reduce.band_hz");
         }
         sources.bands = in.at(v);
       }},
      {"path",
       [&](const YAML::Node& v) {
         const std::string name = in.text(v, "reduce.path");
         const std::optional<ReductionPath> path = reduction_path_named(name);
         if (!path)
           in.fail(v, fmt::format("reduce.path must be one of {}, got '{}'", kReductionPathNames,
                                  name));
         spec.reduce->path = *path;
         sources.path = in.at(v);
       }},
  };
  const std::vector<SpecReader::Key> discretize_keys = {
      {"sample_time",
       [&](const YAML::Node& v) {
         spec.discretize->sample_time = in.positive(v, "discretize.sample_time");
       }},
      {"method",
       [&](const YAML::Node& v) {
         const std::string name = in.text(v, "discretize.method");
         if (!parse_discretization_method(name, spec.discretize->method))
           in.fail(v, fmt::format("discretize.method must be zoh, foh, tustin or prewarp, got "
                                  "'{}'",
                                  name));
       }},
      {"prewarp_hz",
       [&](const YAML::Node& v) {
         spec.discretize->prewarp_hz = in.positive(v, "discretize.prewarp_hz");
       }},
  };
  const std::vector<SpecReader::Key> emit_keys = {
      {"name",
       [&](const YAML::Node& v) {
         spec.name = in.text(v, "emit.name");
         if (const auto problem = class_name_problem(spec.name))
           in.fail(v, fmt::format("'emit.name' must be an identifier the generated code can use "
                                  "as its class and file name (docs/spec.md): {}",
                                  printable_name(*problem)));
         has_emit_name = true;
       }},
      {"namespace",
       [&](const YAML::Node& v) {
         spec.name_space = in.text(v, "emit.namespace");
         if (const auto problem = namespace_problem(spec.name_space))
           in.fail(v, fmt::format("'emit.namespace' must be identifiers joined by ::, e.g. "
                                  "rig::washer, that the generated code can use (docs/spec.md): "
                                  "{}",
                                  printable_name(*problem)));
       }},
      {"scalar",
       [&](const YAML::Node& v) {
         if (!parse_scalar_type(in.text(v, "emit.scalar"), spec.scalar))
           in.fail(v, "emit.scalar must be float or double");
       }},
      {"realization",
       [&](const YAML::Node& v) {
         if (!parse_realization_form(in.text(v, "emit.realization"), spec.realization))
           in.fail(v, "emit.realization must be dense, modal or schur");
       }},
      {"dir", [&](const YAML::Node& v) { spec.dir = base / in.text(v, "emit.dir"); }},
      {"c_wrapper", [&](const YAML::Node& v) { spec.c_wrapper = in.boolean(v, "emit.c_wrapper"); }},
      {"max_condition",
       [&](const YAML::Node& v) { spec.max_condition = in.positive(v, "emit.max_condition"); }},
      {"precision_tolerance",
       [&](const YAML::Node& v) {
         spec.precision_tolerance = in.positive(v, "emit.precision_tolerance");
       }},
  };
  // verify: (rtmor compare). The tolerance keys are the metric names of verify/metric.hpp.
  std::vector<SpecReader::Key> tolerance_keys;
  for (const auto& name : metric_names()) {
    tolerance_keys.push_back({name, [&, name](const YAML::Node& v) {
                                spec.verify->tolerances[name] =
                                    in.positive(v, "verify.tolerances." + name);
                              }});
  }
  SourceLocation band_at, duration_at;
  const std::vector<SpecReader::Key> verify_keys = {
      {"signals",
       [&](const YAML::Node& v) {
         if (!v.IsSequence() || v.size() == 0)
           in.fail(v,
                   "verify.signals must be a non-empty list of step, impulse, chirp, noise or "
                   "{csv: file}");
         for (const auto& item : v) {
           VerifySignalSpec signal;
           signal.at = in.at(item);
           if (item.IsMap()) {
             in.mapping(item, "a verify.signals entry",
                        {{"csv", [&](const YAML::Node& path) {
                            signal.csv = base / in.text(path, "verify.signals.csv");
                          }}});
             if (signal.csv.empty())
               in.fail(item, "a verify.signals mapping needs csv: <file>");
             signal.kind = SignalKind::kRecorded;
           } else {
             const std::string name = item.IsScalar() ? item.Scalar() : std::string();
             bool known = false;
             for (const auto& [spelling, kind] : kSignalKinds) {
               if (name == spelling) {
                 signal.kind = kind;
                 known = true;
               }
             }
             if (!known)
               in.fail(item, fmt::format("verify.signals entries are step, impulse, chirp, noise "
                                         "or {{csv: file}}, got '{}'",
                                         name));
             for (const auto& earlier : spec.verify->signals) {
               if (earlier.kind == signal.kind)
                 in.fail(item, fmt::format("verify.signals lists '{}' twice", name));
             }
           }
           spec.verify->signals.push_back(std::move(signal));
         }
       }},
      {"duration",
       [&](const YAML::Node& v) {
         spec.verify->duration = in.positive(v, "verify.duration");
         duration_at = in.at(v);
       }},
      {"band_hz",
       [&](const YAML::Node& v) {
         band_at = in.at(v);
         if (!v.IsSequence() || v.size() != 2)
           in.fail(v, "verify.band_hz must be a list [low, high] of two frequencies in Hz");
         const double lo = in.positive(v[0], "verify.band_hz[0]");
         const double hi = in.positive(v[1], "verify.band_hz[1]");
         if (!(lo < hi))
           in.fail(v, fmt::format("verify.band_hz must be [low, high] with low < high, got "
                                  "[{}, {}]",
                                  lo, hi));
         spec.verify->band_min_hz = lo;
         spec.verify->band_max_hz = hi;
       }},
      {"tolerances",
       [&](const YAML::Node& v) {
         in.mapping(v, "verify.tolerances", tolerance_keys);
         if (spec.verify->tolerances.empty())
           in.fail(v, "verify.tolerances must set at least one limit");
       }},
      {"frequency_points",
       [&](const YAML::Node& v) {
         spec.verify->frequency_points = in.count(v, "verify.frequency_points");
         if (spec.verify->frequency_points < 2)
           in.fail(v, "verify.frequency_points must be at least 2");
         if (spec.verify->frequency_points > kMaxFrequencyPoints)
           in.fail(v, fmt::format("verify.frequency_points is {}, above the limit of {} (each "
                                  "point is a complex solve per model; the plots need a few "
                                  "hundred)",
                                  spec.verify->frequency_points, kMaxFrequencyPoints));
       }},
      {"noise_seed",
       [&](const YAML::Node& v) {
         const auto value = v.IsScalar() ? parse_integer_token(v.Scalar()) : std::nullopt;
         if (!value || *value < 0)
           in.fail(v, "verify.noise_seed must be a whole number >= 0");
         spec.verify->noise_seed = static_cast<std::uint64_t>(*value);
       }},
  };

  const std::vector<SpecReader::Key> top_keys = {
      {"model",
       [&](const YAML::Node& v) {
         const std::filesystem::path model = in.text(v, "model");
         spec.model = base / model;
         // Only the last component goes into the output ("." and "plant/washer/" name folders,
         // so the name is taken from the absolute path; the path itself never leaves here).
         std::filesystem::path full = std::filesystem::absolute(spec.model).lexically_normal();
         if (full.filename().empty())
           full = full.parent_path();
         spec.model_name = full.filename().string();
         has_model = true;
       }},
      {"time_unit",
       [&](const YAML::Node& v) {
         spec.units.time = in.text(v, "time_unit");
         if (!seconds_per(spec.units.time))
           in.fail(v, fmt::format("time_unit '{}' is not a time unit; expected s, ms, us, min, h "
                                  "(or an Adams spelling such as MILLISECOND)",
                                  spec.units.time));
       }},
      {"length_unit",
       [&](const YAML::Node& v) {
         spec.units.length = in.text(v, "length_unit");
         if (!meters_per(spec.units.length))
           in.fail(v, fmt::format("length_unit '{}' is not a length unit; expected m, cm, mm, "
                                  "um, km, in, ft (or an Adams spelling such as MILLIMETER)",
                                  spec.units.length));
       }},
      {"force_unit",
       [&](const YAML::Node& v) {
         spec.units.force = in.text(v, "force_unit");
         if (!newtons_per(spec.units.force))
           in.fail(v, fmt::format("force_unit '{}' is not a force unit; expected N, mN, kN, kgf, "
                                  "lbf (or an Adams spelling such as NEWTON)",
                                  spec.units.force));
       }},
      {"inputs",
       [&](const YAML::Node& v) {
         spec.inputs = in.names(v, "inputs");
         spec.inputs_at = in.at(v);
       }},
      {"outputs",
       [&](const YAML::Node& v) {
         spec.outputs = in.names(v, "outputs");
         spec.outputs_at = in.at(v);
       }},
      {"reduce",
       [&](const YAML::Node& v) {
         spec.reduce.emplace();
         spec.reduce_at = in.at(v);
         sources.selection = in.at(v);
         in.mapping(v, "reduce", reduce_keys);
         check_reduction_options(*spec.reduce, sources);
       }},
      {"discretize",
       [&](const YAML::Node& v) {
         spec.discretize.emplace();
         spec.discretize_at = in.at(v);
         in.mapping(v, "discretize", discretize_keys);
         if (!(spec.discretize->sample_time > 0.0))
           in.fail(v, "discretize needs sample_time (seconds)");
         const bool prewarp = spec.discretize->method == DiscretizationMethod::kPrewarp;
         if (prewarp != (spec.discretize->prewarp_hz > 0.0))
           in.fail(v, "discretize.prewarp_hz is required with method prewarp, and only there");
       }},
      {"emit",
       [&](const YAML::Node& v) {
         in.mapping(v, "emit", emit_keys);
         EmitOptions options;
         options.name = spec.name;
         options.name_space = spec.name_space;
         if (spec.c_wrapper && has_emit_name) {
           if (const auto problem = c_prefix_problem(options))
             in.fail(v, fmt::format("emit.c_wrapper: {}; choose another emit.name or "
                                    "emit.namespace",
                                    *problem));
         }
       }},
      {"verify",
       [&](const YAML::Node& v) {
         spec.verify.emplace();
         spec.verify->at = in.at(v);
         in.mapping(v, "verify", verify_keys);
         if (spec.verify->tolerances.empty())
           in.fail(v,
                   "verify needs tolerances (e.g. {hinf_relative: 1e-2}): without limits "
                   "compare would pass whatever the model does");
       }},
  };
  if (root.IsNull())
    throw InputError({where}, "the spec is empty; it needs at least 'model' and 'emit'");
  in.mapping(root, "the spec", top_keys);
  if (!has_model)
    throw InputError({where}, "the spec has no 'model' (the path of the model to compile)");
  if (!has_emit_name)
    throw InputError({where}, "the spec has no 'emit.name' (the class and file name)");
  if (spec.verify && spec.discretize) {
    // The comparison runs at the rig period, so a chirp above the Nyquist frequency would be
    // sampled into a lower one (aliased) and the discrete frequency metrics would not exist.
    const double nyquist = 0.5 / spec.discretize->sample_time;
    if (!(spec.verify->band_max_hz < nyquist))
      throw InputError(band_at.file.empty() ? spec.verify->at : band_at,
                       fmt::format("verify.band_hz must end below the Nyquist frequency "
                                   "1/(2*sample_time) = {} Hz, got {} Hz",
                                   nyquist, spec.verify->band_max_hz));
  }

  if (spec.verify && spec.discretize) {
    // Every generated signal holds duration / T + 1 samples per input, and each model's response
    // as many per output; a duration that is a typo (2e6 for 2.0) must fail here, not after
    // gigabytes of signals.
    const double samples = spec.verify->duration / spec.discretize->sample_time;
    if (!(samples <= static_cast<double>(kMaxVerifySamples)))
      throw InputError(duration_at.file.empty() ? spec.verify->at : duration_at,
                       fmt::format("verify.duration {} s at the rig period {} s is {:.3g} samples "
                                   "per signal, above the limit of {}",
                                   spec.verify->duration, spec.discretize->sample_time, samples,
                                   kMaxVerifySamples));
  }

  auto& o = spec.options;
  o.emplace_back("model", spec.model_name);
  // Only when given, so that the headers of specs without them read as before.
  if (!spec.units.time.empty())
    o.emplace_back("time_unit", spec.units.time);
  if (!spec.units.length.empty())
    o.emplace_back("length_unit", spec.units.length);
  if (!spec.units.force.empty())
    o.emplace_back("force_unit", spec.units.force);
  if (spec.inputs)
    o.emplace_back("inputs", joined(*spec.inputs));
  if (spec.outputs)
    o.emplace_back("outputs", joined(*spec.outputs));
  if (spec.reduce) {
    o.emplace_back("reduce.method", std::string(to_string(spec.reduce->method)));
    if (spec.reduce->order)
      o.emplace_back("reduce.order", fmt::format("{}", *spec.reduce->order));
    if (spec.reduce->error_budget)
      o.emplace_back("reduce.error_budget", fmt::format("{}", *spec.reduce->error_budget));
    if (spec.reduce->hsv_tolerance)
      o.emplace_back("reduce.hsv_tol", fmt::format("{}", *spec.reduce->hsv_tolerance));
    // Only when given, so that the headers of specs without them read as before.
    if (sources.stability_margin.line > 0)
      o.emplace_back("reduce.stability_margin", fmt::format("{}", spec.reduce->stability_margin));
    if (spec.reduce->stability_boundary)
      o.emplace_back("reduce.stability_boundary",
                     fmt::format("{}", *spec.reduce->stability_boundary));
    if (sources.path.line > 0)
      o.emplace_back("reduce.path", std::string(to_string(spec.reduce->path)));
    if (!spec.reduce->bands.empty()) {
      std::string bands;
      for (const FrequencyBand& b : spec.reduce->bands)
        bands += fmt::format("{}[{}, {}]", bands.empty() ? "" : ", ",
                             b.low / (2 * std::numbers::pi), b.high / (2 * std::numbers::pi));
      o.emplace_back("reduce.band_hz", bands);
    }
  }
  if (spec.discretize) {
    o.emplace_back("discretize.sample_time", fmt::format("{}", spec.discretize->sample_time));
    o.emplace_back("discretize.method", to_string(spec.discretize->method));
    if (spec.discretize->method == DiscretizationMethod::kPrewarp)
      o.emplace_back("discretize.prewarp_hz", fmt::format("{}", spec.discretize->prewarp_hz));
  }
  o.emplace_back("emit.name", spec.name);
  o.emplace_back("emit.namespace", spec.name_space.empty() ? "(global)" : spec.name_space);
  o.emplace_back("emit.scalar", to_string(spec.scalar));
  o.emplace_back("emit.realization", to_string(spec.realization));
  o.emplace_back("emit.max_condition", fmt::format("{}", spec.max_condition));
  o.emplace_back("emit.precision_tolerance", fmt::format("{}", spec.precision_tolerance));
  return spec;
}

}  // namespace rtmor
