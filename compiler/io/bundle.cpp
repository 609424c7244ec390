#include "io/bundle.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "io/adams_view_commands.hpp"
#include "io/adamsmat.hpp"
#include "io/adm_dataset.hpp"
#include "io/controls_script.hpp"
#include "io/format_detection.hpp"
#include "io/matlab_script.hpp"
#include "io/matrix_market.hpp"
#include "io/matrixx_fsave.hpp"
#include "io/motionsolve_xml.hpp"
#include "io/numeric_table.hpp"
#include "io/statematrix_command.hpp"
#include "io/text_lines.hpp"
#include "model/physical_units.hpp"
#include "support/ascii.hpp"
#include "support/errors.hpp"
#include "support/file_io.hpp"
#include "support/input_file.hpp"
#include "support/sha256.hpp"

namespace rtmor {
namespace fs = std::filesystem;

namespace {

// A path that names a file: anything but a folder, also a FIFO, a device or a link that loops or
// points nowhere, so that reading it refuses it with the reason (support/input_file.hpp) instead
// of passing over it in silence.
bool is_file(const fs::path& path) {
  std::error_code ec;
  return entry_exists(path) && !fs::is_directory(path, ec);
}

struct LoadedFile {
  fs::path path;
  std::string bytes;
  FileFormat format = FileFormat::kNumericTable;
  SourceContent content;
};

// The sibling of `base` whose name matches `pattern` for matrix letter `letter`, if it exists
// (case-insensitive on the part after the base).
std::optional<fs::path> find_table(const fs::path& base, const std::string& pattern, char letter) {
  const std::size_t at = pattern.find("{base}");
  if (at != 0)
    return std::nullopt;
  std::string suffix = pattern.substr(6);
  const std::size_t m = suffix.find("{m}");
  if (m != std::string::npos)
    suffix.replace(m, 3, std::string(1, letter));
  const fs::path folder = base.parent_path().empty() ? fs::path(".") : base.parent_path();
  const std::string wanted = ascii_lower(base.filename().string() + suffix);
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    if (!entry.is_directory(ec) && ascii_lower(entry.path().filename().string()) == wanted)
      return base.parent_path().empty() ? entry.path().filename() : entry.path();
  }
  return std::nullopt;
}

// The base and letter when `file`'s name matches a table pattern.
std::optional<std::pair<fs::path, char>> table_base_of(const fs::path& file,
                                                       const ReaderOptions& options) {
  const std::string name = ascii_lower(file.filename().string());
  for (const auto& pattern : options.table_patterns) {
    if (pattern.rfind("{base}", 0) != 0)
      continue;
    for (char letter : {'a', 'b', 'c', 'd'}) {
      std::string suffix = pattern.substr(6);
      const std::size_t m = suffix.find("{m}");
      if (m != std::string::npos)
        suffix.replace(m, 3, std::string(1, letter));
      suffix = ascii_lower(suffix);
      if (name.size() > suffix.size() &&
          name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
        const std::string stem =
            file.filename().string().substr(0, file.filename().string().size() - suffix.size());
        return std::pair{file.parent_path() / stem, letter};
      }
    }
  }
  return std::nullopt;
}

LoadedFile read_file(const fs::path& path, const ReaderOptions& options,
                     const std::vector<std::string>& pinput_elements,
                     const std::vector<std::string>& poutput_elements,
                     const std::string& table_name, Diagnostics* diagnostics) {
  LoadedFile loaded;
  loaded.path = path;
  loaded.bytes = read_file_bytes(path);
  const std::string file = path.string();
  const std::string_view text = prepare_text(loaded.bytes, file, diagnostics);
  loaded.format =
      table_name.empty() ? detect_format(text, file, options) : FileFormat::kNumericTable;
  switch (loaded.format) {
    case FileFormat::kMatrixxFsave:
      loaded.content = read_matrixx_fsave(text, file, options, diagnostics);
      break;
    case FileFormat::kAdamsmat:
      loaded.content = read_adamsmat(text, file, options, diagnostics);
      break;
    case FileFormat::kControlsScript:
      loaded.content = read_controls_script(text, file, options, diagnostics);
      break;
    case FileFormat::kMatlabScript:
      loaded.content = read_matlab_script(text, file, options, diagnostics);
      break;
    case FileFormat::kAdmDataset:
      loaded.content =
          read_adm_dataset(text, file, options, pinput_elements, poutput_elements, diagnostics);
      break;
    case FileFormat::kAdamsViewCommands:
      loaded.content = read_adams_view_commands(text, file, options, pinput_elements,
                                                poutput_elements, diagnostics);
      break;
    case FileFormat::kMotionSolveXml:
      loaded.content = read_motionsolve_xml(text, file, options, diagnostics);
      break;
    case FileFormat::kMatrixMarket:
      throw InputError({file},
                       "a single MatrixMarket file is one matrix; give the model folder "
                       "that holds A.mtx, B.mtx, C.mtx");
    case FileFormat::kNumericTable: {
      const std::string name = table_name.empty() ? std::string("A") : table_name;
      loaded.content.format = "numeric-table";
      loaded.content.file = file;
      const int index = name[0] - 'A';
      loaded.content.matrices[static_cast<std::size_t>(index)] =
          parse_numeric_table(text, file, name, options, diagnostics);
      loaded.content.matrix_locations[static_cast<std::size_t>(index)] = {file};
      break;
    }
  }
  return loaded;
}

struct Sources {
  // In the fixed order: tables a..d, matrix file, .m, .xml, .adm, .cmd.
  std::vector<LoadedFile> files;
};

// The names of one kind from the first source that has them, with that source's file.
std::pair<std::vector<std::string>, std::string> pick_names(
    const std::vector<const SourceContent*>& order,
    std::vector<std::string> SourceContent::*member) {
  for (const auto* c : order) {
    if (!(c->*member).empty())
      return {c->*member, c->file};
  }
  return {{}, {}};
}

void check_name_count(const std::pair<std::vector<std::string>, std::string>& names, Index count,
                      const char* kind, const char* dimension) {
  if (names.first.empty() || static_cast<Index>(names.first.size()) == count)
    return;
  throw InputError({names.second},
                   fmt::format("{} {} names for {} {}s ({}); the names do not fit the matrices",
                               names.first.size(), kind, count, kind, dimension));
}

void warn_large_values(const StateSpace& model, const std::string& source,
                       Diagnostics* diagnostics) {
  const Matrix* matrices[] = {&model.A, &model.B, &model.C, &model.D};
  for (int k = 0; k < 4; ++k) {
    const Matrix& m = *matrices[k];
    for (Index j = 0; j < m.cols(); ++j) {
      for (Index i = 0; i < m.rows(); ++i) {
        if (std::isfinite(m(i, j)) && std::abs(m(i, j)) > 1e12) {
          warn(diagnostics, {source},
               fmt::format("{}({},{}) = {:g} exceeds 1e12 in magnitude: check the units and "
                           "scaling of the export",
                           model_matrix_name(k), i + 1, j + 1, m(i, j)));
          return;
        }
      }
    }
  }
}

// The symbol of a base unit the export or the options name (`MILLIMETER` -> `mm`), the SI one
// when none is named; an InputError at `source` for a name that is not a unit of `dimension`.
std::string base_symbol(const std::string& name, const Dimension& dimension, const char* kind,
                        const char* expected, const std::string& source) {
  if (name.empty())
    return si_unit(dimension);
  const auto symbol = unit_symbol(name, dimension);
  if (!symbol)
    throw InputError({source},
                     fmt::format("unknown {} unit '{}'; expected {}", kind, name, expected));
  return *symbol;
}

// The unit of each of the `count` signals of one kind, in the base units, from the first dataset
// or command file that knows its dimension; unknown otherwise, with the first reason given. A
// source's signals are taken by position, as its names are (its PINPUT / plant input lists the
// columns of B in order), and only from a source that lists as many signals as the model has.
std::vector<SignalUnit> units_of(std::size_t count, const Sources& sources,
                                 std::vector<SignalDimension> SourceContent::*dimensions_member,
                                 const BaseUnits& base) {
  std::vector<SignalUnit> units(count);
  std::vector<std::string> reasons(count);
  for (const FileFormat format : {FileFormat::kAdmDataset, FileFormat::kAdamsViewCommands}) {
    for (const auto& f : sources.files) {
      const auto& dimensions = f.content.*dimensions_member;
      if (f.format != format || dimensions.size() != count)
        continue;
      for (std::size_t i = 0; i < count; ++i) {
        if (units[i].known())
          continue;
        const SignalDimension& d = dimensions[i];
        const std::string where = to_string(d.where);
        const std::string origin = d.origin.empty() ? where : where + ": " + d.origin;
        if (d.measure.dimension) {
          units[i].unit = function_unit(d.measure, base);
          units[i].origin = origin;
        } else if (reasons[i].empty()) {
          reasons[i] = origin + ": " + d.measure.reason;
        }
      }
    }
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (!units[i].known())
      units[i].origin =
          reasons[i].empty() ? "the export does not say what it measures" : reasons[i];
  }
  return units;
}

// A signal of unknown dimension in a model whose units are not SI keeps the export's values:
// said once per signal, with what the user can do about it.
void warn_unknown_units(const std::vector<std::string>& names, const std::vector<SignalUnit>& units,
                        const char* kind, const std::string& source, Diagnostics* diagnostics) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (units[i].known())
      continue;
    warn(diagnostics, {source},
         fmt::format("{} '{}' has no known dimension ({}): its values are left in the export's "
                     "units, not converted to SI; to convert it, state its unit: `rtmor convert` "
                     "the model to a folder and give `unit:` for it in the folder's signals.yaml",
                     kind, names[i], units[i].origin));
  }
}

StateSpace merge(const Sources& sources, const std::string& source_path, const UnitOptions& units,
                 Diagnostics* diagnostics) {
  // Matrices from one source only; a table set counts as one source.
  std::vector<const LoadedFile*> matrix_files;
  bool tables = false;
  for (const auto& f : sources.files) {
    if (!f.content.has_matrices())
      continue;
    if (f.format == FileFormat::kNumericTable) {
      if (tables)
        continue;
      tables = true;
    }
    matrix_files.push_back(&f);
  }
  if (matrix_files.empty()) {
    std::vector<const SourceContent*> contents;
    for (const auto& f : sources.files)
      contents.push_back(&f.content);
    throw InputError({source_path},
                     names_only_message(contents, fs::path(source_path).stem().string()));
  }
  if (matrix_files.size() > 1) {
    throw InputError({source_path},
                     fmt::format("two sources hold matrices: {} and {}; keep one",
                                 matrix_files[0]->path.string(), matrix_files[1]->path.string()));
  }
  std::array<std::optional<Matrix>, 4> m;
  const SourceContent* matrix_content = &matrix_files[0]->content;
  for (const auto& f : sources.files) {
    if (f.format == FileFormat::kNumericTable || &f.content == matrix_content) {
      for (std::size_t k = 0; k < 4; ++k) {
        if (f.content.matrices[k])
          m[k] = f.content.matrices[k];
      }
    }
  }
  if (!m[0])
    throw InputError({matrix_files[0]->path.string()}, "A is absent; a model needs A");
  const Index n = m[0]->rows();
  // Names, per kind from the first source that has them (docs/formats.md, "Bundles and names").
  std::vector<const SourceContent*> order = {matrix_content};
  for (const FileFormat names_source :
       {FileFormat::kControlsScript, FileFormat::kAdmDataset, FileFormat::kAdamsViewCommands,
        FileFormat::kMotionSolveXml}) {
    for (const auto& f : sources.files) {
      if (f.format == names_source)
        order.push_back(&f.content);
    }
  }
  const auto inputs = pick_names(order, &SourceContent::input_names);
  const auto outputs = pick_names(order, &SourceContent::output_names);
  const auto states = pick_names(order, &SourceContent::state_names);

  const auto nonempty = [](const std::optional<Matrix>& x) { return x && x->size() > 0; };
  Index mm = nonempty(m[1])   ? m[1]->cols()
             : nonempty(m[3]) ? m[3]->cols()
                              : static_cast<Index>(inputs.first.size());
  Index p = nonempty(m[2])   ? m[2]->rows()
            : nonempty(m[3]) ? m[3]->rows()
                             : static_cast<Index>(outputs.first.size());
  const std::string matrix_file = matrix_files[0]->path.string();
  const auto absent = [&](int k, Index needed, const char* why) {
    throw InputError({matrix_file},
                     fmt::format("{} is absent, but the model has {} {} (Adams leaves {} out when "
                                 "the export has no plant {})",
                                 model_matrix_name(k), needed, k == 1 ? "inputs" : "outputs",
                                 k == 1 ? "B and D" : "C and D", why));
  };
  if (!m[1] && !m[2]) {
    // Legitimate for an export without plant inputs and outputs, but also what a matrix file cut
    // after A looks like: a model nothing can drive or observe is never accepted in silence.
    warn(diagnostics, {matrix_file},
         "B and C are absent: the model has no inputs and no outputs (an export without plant "
         "inputs and outputs; if the export had them, the file was cut short after A)");
  }
  if (!m[1]) {
    if (mm > 0)
      absent(1, mm, "input");
    m[1] = Matrix(n, 0);
  }
  if (!m[2]) {
    if (p > 0)
      absent(2, p, "output");
    m[2] = Matrix(0, n);
  }
  // An empty table (0 rows, unknown columns) takes its shape from the rest of the set
  // (docs/formats.md, "Numeric tables").
  if (m[1]->size() == 0 && mm == 0)
    m[1] = Matrix(n, 0);
  if (m[2]->size() == 0 && p == 0)
    m[2] = Matrix(0, n);
  if (!m[3]) {
    if (mm > 0 && p > 0) {
      warn(diagnostics, {matrix_file}, fmt::format("D is absent; taken as zero ({}x{})", p, mm));
    }
    m[3] = Matrix::Zero(p, mm);
  } else if (m[3]->size() == 0 && (mm == 0 || p == 0)) {
    m[3] = Matrix(p, mm);
  }

  StateSpace model;
  model.A = std::move(*m[0]);
  model.B = std::move(*m[1]);
  model.C = std::move(*m[2]);
  model.D = std::move(*m[3]);
  if (matrix_content->sample_time)
    model.sample_time = *matrix_content->sample_time;
  {
    // Shapes first (with the standard messages), then the names against them.
    StateSpace shapes = model;
    shapes.input_names.clear();
    shapes.output_names.clear();
    shapes.state_names.clear();
    fill_default_names(shapes);
    validate(shapes, source_path);
  }
  check_name_count(inputs, model.inputs(), "input", "columns of B");
  check_name_count(outputs, model.outputs(), "output", "rows of C");
  check_name_count(states, model.states(), "state", "rows of A");
  model.input_names = inputs.first;
  model.output_names = outputs.first;
  model.state_names = states.first;
  fill_default_names(model);

  Sha256 digest;
  std::vector<std::string> formats;
  for (const auto& f : sources.files) {
    digest.update(f.path.filename().string() + "\n").update(f.bytes);
    if (std::find(formats.begin(), formats.end(), f.content.format) == formats.end())
      formats.push_back(f.content.format);
  }
  model.provenance = {source_path, fmt::format("{}", fmt::join(formats, "+")), digest.hex()};
  if (n > 5000) {
    warn(diagnostics, {matrix_file},
         fmt::format("{} states: more than 5000; check the export (flexible bodies with many "
                     "modes?) — dense analysis will be slow",
                     n));
  }
  warn_large_values(model, matrix_file, diagnostics);

  // Units: the user's options, else those the matrix file itself states (an ADAMSMAT2 header:
  // the units of those very numbers), else the .adm UNITS, else the .cmd default units, else the
  // default (the dataset is what the solver ran; the command file is what View would build).
  std::optional<AdamsUnits> stated_units = matrix_content->units;
  for (const auto& f : sources.files) {
    if (f.content.units && !matrix_content->units &&
        (!stated_units || f.format == FileFormat::kAdmDataset))
      stated_units = f.content.units;
  }
  std::string time = units.time, length = units.length, force = units.force;
  std::string source;
  if (units.given()) {
    source = "options";
    if (stated_units) {
      warn(diagnostics, stated_units->where,
           fmt::format("the {} say LENGTH={} TIME={} FORCE={}; the options given take precedence",
                       stated_units->origin, stated_units->length, stated_units->time,
                       stated_units->force));
      if (time.empty())
        time = stated_units->time;
      if (length.empty())
        length = stated_units->length;
      if (force.empty())
        force = stated_units->force;
    }
  } else if (stated_units) {
    time = stated_units->time;
    length = stated_units->length;
    force = stated_units->force;
    source = fmt::format(
        "{} (LENGTH={}, TIME={}, FORCE={}, MASS={}{})", stated_units->origin, stated_units->length,
        stated_units->time, stated_units->force, stated_units->mass,
        stated_units->angle.empty()
            ? std::string()
            : fmt::format(", ANGLE={} (View's; the solver measures radians)", stated_units->angle));
  }
  const BaseUnits base{
      base_symbol(length, kLength, "length",
                  "m, cm, mm, km, in, ft or an Adams name such as MILLIMETER", source_path),
      base_symbol(time, kTime, "time", "s, ms, us, min, h or an Adams name such as MILLISECOND",
                  source_path),
      base_symbol(force, kForce, "force", "N, mN, kN, kgf, lbf or an Adams name such as NEWTON",
                  source_path),
      "rad"};
  model.input_units =
      units_of(model.input_names.size(), sources, &SourceContent::input_dimensions, base);
  model.output_units =
      units_of(model.output_names.size(), sources, &SourceContent::output_dimensions, base);
  const BaseUnits si;
  if (base.length != si.length || base.time != si.time || base.force != si.force) {
    warn_unknown_units(model.input_names, model.input_units, "input", source_path, diagnostics);
    warn_unknown_units(model.output_names, model.output_units, "output", source_path, diagnostics);
  }
  const double tau = *seconds_per(base.time);
  validate(model, source_path);
  rescale_to_si(model, tau,
                source.empty()
                    ? std::string("default (the export states no units; s, m and N assumed)")
                    : fmt::format("{}; converted from time {}, length {}, force {}", source,
                                  base.time, base.length, base.force));
  validate(model, source_path);
  return model;
}

}  // namespace

bool is_adams_model(const fs::path& path, const ReaderOptions& options) {
  if (is_file(path))
    return true;
  std::error_code ec;
  if (fs::is_directory(path, ec))
    return false;
  for (const char* ext : {".mat", ".m", ".adm", ".cmd", ".xml"}) {
    if (is_file(fs::path(path.string() + ext)))
      return true;
  }
  for (const auto& pattern : options.table_patterns) {
    if (find_table(path, pattern, 'a'))
      return true;
  }
  return false;
}

namespace {

// The files an export at `path` consists of, in the order they are read: the one-matrix
// tables (letter, file), then the matrix file given alone (if any) and its siblings
// {base}.mat/.m/.adm/.cmd/.xml. The resolution of read_adams_model, shared with
// adams_model_files so that the listed files are those the reader opens.
struct BundleFiles {
  std::vector<std::pair<char, fs::path>> tables;
  std::optional<fs::path> single;
  std::vector<fs::path> others;  // the single file first
};

BundleFiles bundle_files(const fs::path& path, const ReaderOptions& options) {
  BundleFiles files;
  fs::path base = path;
  if (is_file(path)) {
    const std::string bytes = read_file_bytes(path);
    const std::string_view text = prepare_text(bytes, path.string(), nullptr);
    if (detect_format(text, path.string(), options) == FileFormat::kNumericTable) {
      const auto table = table_base_of(path, options);
      if (!table) {
        throw InputError({path.string()},
                         fmt::format("a numeric table holds one matrix, and its name does not say "
                                     "which: name the files by one of the patterns {} (m = a, b, "
                                     "c, d) and give the base",
                                     fmt::join(options.table_patterns, ", ")));
      }
      base = table->first;
    } else {
      files.single = path;
      base = path.parent_path() / path.stem();
    }
  } else if (!is_adams_model(path, options)) {
    throw InputError({path.string()},
                     "no such file, and no bundle {base}.a/.b/.c/.d, "
                     "{base}.mat, {base}.m, {base}.adm, {base}.cmd or {base}.xml beside it");
  }
  // Tables first, then the matrix file, the Controls script and the dataset.
  if (!files.single) {
    for (char letter : {'a', 'b', 'c', 'd'}) {
      for (const auto& pattern : options.table_patterns) {
        if (const auto file = find_table(base, pattern, letter)) {
          files.tables.emplace_back(letter, *file);
          break;
        }
      }
    }
  }
  if (files.single)
    files.others.push_back(*files.single);
  std::error_code ec;
  for (const char* ext : {".mat", ".m", ".adm", ".cmd", ".xml"}) {
    const fs::path candidate(base.string() + ext);
    if (is_file(candidate) && (!files.single || !fs::equivalent(candidate, *files.single, ec)))
      files.others.push_back(candidate);
  }
  return files;
}

}  // namespace

std::vector<fs::path> adams_model_files(const fs::path& path, const ReaderOptions& options) {
  BundleFiles files = bundle_files(path, options);
  std::vector<fs::path> out;
  for (auto& [letter, file] : files.tables)
    out.push_back(std::move(file));
  for (auto& file : files.others)
    out.push_back(std::move(file));
  return out;
}

StateSpace read_adams_model(const fs::path& path, const ReaderOptions& options,
                            const UnitOptions& units, Diagnostics* diagnostics) {
  Sources sources;
  const BundleFiles files = bundle_files(path, options);
  const std::optional<fs::path>& single = files.single;
  for (const auto& [letter, file] : files.tables) {
    const std::string name(1, ascii_upper(letter));
    sources.files.push_back(read_file(file, options, {}, {}, name, diagnostics));
  }
  const std::vector<fs::path>& others = files.others;
  // The Controls script names the PINPUT/POUTPUT elements the .adm (.cmd) choice depends on:
  // read the others in two passes, datasets and command files last.
  std::vector<std::string> pinputs, poutputs;
  std::vector<fs::path> datasets;
  bool single_has_matrices = false;
  for (const auto& file : others) {
    {
      const std::string bytes = read_file_bytes(file);
      const std::string_view text = prepare_text(bytes, file.string(), nullptr);
      const FileFormat format = detect_format(text, file.string(), options);
      if (format == FileFormat::kAdmDataset || format == FileFormat::kAdamsViewCommands) {
        datasets.push_back(file);
        continue;
      }
    }
    LoadedFile loaded = read_file(file, options, {}, {}, "", diagnostics);
    if (loaded.format == FileFormat::kControlsScript) {
      pinputs = loaded.content.pinput_elements;
      poutputs = loaded.content.poutput_elements;
    }
    if (single && file == *single) {
      single_has_matrices = loaded.content.has_matrices();
    } else if (single_has_matrices && loaded.content.has_matrices()) {
      warn(diagnostics, {file.string()},
           fmt::format("matrices in this sibling ignored; they come from {}", single->string()));
      loaded.content.matrices = {};
    }
    sources.files.push_back(std::move(loaded));
  }
  for (const auto& file : datasets)
    sources.files.push_back(read_file(file, options, pinputs, poutputs, "", diagnostics));
  return merge(sources, path.string(), units, diagnostics);
}

}  // namespace rtmor
