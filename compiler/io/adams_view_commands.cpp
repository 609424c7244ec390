#include "io/adams_view_commands.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <optional>

#include "io/number_token.hpp"
#include "io/plant_elements.hpp"
#include "io/text_lines.hpp"
#include "support/ascii.hpp"

namespace rtmor {
namespace {

// One command with its physical lines joined. Each segment records where a piece of the joined
// text came from, so that a word deep in a continued command is still reported at its own line
// and column.
struct JoinedCommand {
  struct Segment {
    std::size_t offset;  // in `text`
    long line;
    long column;  // of the segment's first byte in its line
  };
  std::string text;
  std::vector<Segment> segments;

  SourceLocation location(std::size_t offset, const std::string& file) const {
    auto it = std::upper_bound(segments.begin(), segments.end(), offset,
                               [](std::size_t o, const Segment& s) { return o < s.offset; });
    if (it != segments.begin())
      --it;
    return {file, it->line, it->column + static_cast<long>(offset - it->offset)};
  }
  long first_line() const { return segments.empty() ? 0 : segments.front().line; }
};

struct Word {
  std::string text;  // without the quotes of a quoted string
  std::size_t offset = 0;
};

struct Parameter {
  std::string key;  // lower case
  std::vector<Word> values;
  std::size_t offset = 0;
};

struct Command {
  std::string words;  // the command words, lower case, joined by one blank
  std::vector<Parameter> parameters;
  JoinedCommand joined;
};

// The part of `line` before its comment, and the parenthesis depth carried to the next line.
// A `!` opens a comment at the start of the line or after a blank, outside quotes and outside
// parentheses; `(! x)` is the command language's negation.
std::string_view strip_comment(std::string_view line, int& depth, const LineReader& reader) {
  bool quoted = false;
  long quote_column = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      quoted = c != '"';
      continue;
    }
    if (c == '"') {
      quoted = true;
      quote_column = static_cast<long>(i + 1);
    } else if (c == '(') {
      ++depth;
    } else if (c == ')') {
      depth = std::max(0, depth - 1);
    } else if (c == '!' && depth == 0 &&
               (trim_blanks(line.substr(0, i)).empty() || is_blank(line[i - 1]))) {
      return line.substr(0, i);
    }
  }
  if (quoted)
    reader.fail(quote_column, "a quoted string has no closing '\"' on its line");
  return line;
}

// Physical lines -> commands: comments removed, `&` continuations joined with one blank.
std::vector<JoinedCommand> join_commands(std::string_view text, const std::string& file) {
  LineReader reader(text, file);
  std::vector<JoinedCommand> commands;
  JoinedCommand current;
  bool continued = false;
  long continued_at = 0;
  int depth = 0;
  while (reader.next_line()) {
    const std::string_view raw = reader.line();
    std::string_view code = strip_comment(raw, depth, reader);
    while (!code.empty() && is_blank(code.back()))
      code.remove_suffix(1);
    const bool continues = !code.empty() && code.back() == '&';
    if (continues)
      code.remove_suffix(1);
    std::size_t lead = 0;
    while (lead < code.size() && is_blank(code[lead]))
      ++lead;
    if (lead < code.size()) {
      if (!current.text.empty())
        current.text += ' ';
      current.segments.push_back(
          {current.text.size(), reader.line_number(), static_cast<long>(lead + 1)});
      current.text.append(code.substr(lead));
    }
    if (continues) {
      continued = true;
      continued_at = reader.line_number();
      continue;
    }
    // A comment or blank line inside a continued command does not end it.
    if (continued && lead >= code.size())
      continue;
    continued = false;
    depth = 0;
    if (!current.text.empty())
      commands.push_back(std::move(current));
    current = {};
  }
  if (continued) {
    throw InputError({file, continued_at, 0},
                     "the line ends with '&' (the command continues), but the file ends there");
  }
  return commands;
}

// Splits a joined command into words and parameters. A word ends at a blank, ',' or '=' outside
// quotes and parentheses; a word that is one quoted string loses its quotes.
Command parse_command(JoinedCommand joined, const std::string& file) {
  struct Token {
    bool equals;
    Word word;
  };
  std::vector<Token> tokens;
  const std::string& t = joined.text;
  std::size_t i = 0;
  while (i < t.size()) {
    const char c = t[i];
    if (is_blank(c) || c == ',') {
      ++i;
      continue;
    }
    if (c == '=') {
      tokens.push_back({true, {"=", i}});
      ++i;
      continue;
    }
    const std::size_t start = i;
    int depth = 0;
    std::size_t open_at = 0;
    while (i < t.size()) {
      const char d = t[i];
      if (d == '"') {
        const std::size_t close = t.find('"', i + 1);
        if (close == std::string::npos)  // strip_comment checks that quotes close: defensive
          throw InputError(joined.location(i, file), "a quoted string has no closing '\"'");
        i = close + 1;
        continue;
      }
      if (d == '(') {
        if (depth++ == 0)
          open_at = i;
      } else if (d == ')') {
        depth = std::max(0, depth - 1);
      } else if (depth == 0 && (is_blank(d) || d == ',' || d == '=')) {
        break;
      }
      ++i;
    }
    if (depth > 0) {
      throw InputError(joined.location(open_at, file),
                       "this '(' is not closed before the command ends");
    }
    std::string text = t.substr(start, i - start);
    if (text.size() >= 2 && text.front() == '"' && text.back() == '"' &&
        text.find('"', 1) == text.size() - 1)
      text = text.substr(1, text.size() - 2);
    tokens.push_back({false, {std::move(text), start}});
  }

  Command command;
  const auto is_key = [&](std::size_t k) {
    return !tokens[k].equals && k + 1 < tokens.size() && tokens[k + 1].equals;
  };
  const auto stray_equals = [&](std::size_t k) {
    throw InputError(joined.location(tokens[k].word.offset, file),
                     "'=' without a parameter name before it");
  };
  std::size_t k = 0;
  for (; k < tokens.size() && !is_key(k); ++k) {
    if (tokens[k].equals)
      stray_equals(k);
    if (!command.words.empty())
      command.words += ' ';
    command.words += ascii_lower(tokens[k].word.text);
  }
  while (k < tokens.size()) {
    Parameter p;
    p.key = ascii_lower(tokens[k].word.text);
    p.offset = tokens[k].word.offset;
    for (k += 2; k < tokens.size() && !is_key(k); ++k) {
      if (tokens[k].equals)
        stray_equals(k);
      p.values.push_back(tokens[k].word);
    }
    command.parameters.push_back(std::move(p));
  }
  command.joined = std::move(joined);
  return command;
}

class CommandView {
 public:
  CommandView(const Command& command, const std::string& file) : c_(command), file_(file) {}

  SourceLocation at(std::size_t offset) const { return c_.joined.location(offset, file_); }
  SourceLocation start() const { return {file_, c_.joined.first_line(), 0}; }

  // The parameter `key`, nullptr when absent; an error when it is given twice.
  const Parameter* find(std::string_view key) const {
    const Parameter* found = nullptr;
    for (const auto& p : c_.parameters) {
      if (p.key != key)
        continue;
      if (found != nullptr) {
        throw InputError(at(p.offset),
                         fmt::format("'{}' is given twice in this '{}' command", key, c_.words));
      }
      found = &p;
    }
    return found;
  }

  const Parameter& require(std::string_view key) const {
    const Parameter* p = find(key);
    if (p == nullptr || p->values.empty()) {
      throw InputError(start(), fmt::format("this '{}' command has no '{} = ...' (or an empty "
                                            "one); expected a list",
                                            c_.words, key));
    }
    return *p;
  }

  // The one value of `key` (nullopt when absent).
  std::optional<Word> single(std::string_view key) const {
    const Parameter* p = find(key);
    if (p == nullptr)
      return std::nullopt;
    if (p->values.size() != 1) {
      throw InputError(at(p->offset),
                       fmt::format("'{}' has {} values; expected one", key, p->values.size()));
    }
    return p->values.front();
  }

  long adams_id() const {
    const auto word = single("adams_id");
    if (!word)
      return 0;
    const auto id = parse_integer_token(word->text);
    if (!id || *id < 1 || *id > 1000000000) {
      throw InputError(at(word->offset),
                       fmt::format("adams_id = {}; expected a whole number >= 1", word->text));
    }
    return static_cast<long>(*id);
  }

 private:
  const Command& c_;
  const std::string& file_;
};

// `.Load_Test.Controls_Plant_1.x` -> `Controls_Plant_1.x`: the full name without the model.
std::string view_name(std::string_view full, std::string_view model) {
  if (full.empty() || full.front() != '.')
    return std::string(full);
  full.remove_prefix(1);
  if (!model.empty() && full.size() > model.size() + 1 && full.substr(0, model.size()) == model &&
      full[model.size()] == '.')
    return std::string(full.substr(model.size() + 1));
  const std::size_t dot = full.find('.');
  return std::string(dot == std::string_view::npos ? full : full.substr(dot + 1));
}

// A full name as the file writes it, without the leading '.' (the key variables are matched by).
std::string_view without_root(std::string_view full) {
  return (!full.empty() && full.front() == '.') ? full.substr(1) : full;
}

// The expression a parameter holds: its values joined (a long function is written as several
// quoted strings), empty when the parameter is absent.
std::string expression_of(const Parameter* p) {
  std::string text;
  if (p != nullptr) {
    for (const auto& v : p->values)
      text += v.text;
  }
  return text;
}

// The force and torque components of a `force create direct ...` command whose functions can
// apply a plant input (io/adams_variable_dimensions.hpp): a single_component_force by its
// type_of_freedom, a force_vector's and a torque_vector's function parameters, a general_force's
// force and torque function parameters by their names.
void add_force_components(const Command& command, const CommandView& view,
                          AdamsVariables& variables) {
  const std::string kind = command.words.substr(std::string("force create direct ").size());
  std::string name;
  for (const auto& p : command.parameters) {
    if (p.key.size() > 5 && p.key.compare(p.key.size() - 5, 5, "_name") == 0 &&
        p.key.find("marker") == std::string::npos && p.key.find("part") == std::string::npos &&
        !p.values.empty())
      name = p.values.front().text;
  }
  const std::string label = fmt::format("{} {}", kind, name.empty() ? "(unnamed)" : name);
  if (kind == "single_component_force") {
    const auto freedom = view.single("type_of_freedom");
    const std::string type = freedom ? ascii_lower(freedom->text) : std::string();
    std::string function = expression_of(view.find("function"));
    if (function.empty() || (type != "translational" && type != "rotational"))
      return;
    variables.add_force({std::move(function), type == "rotational" ? kTorque : kForce,
                         fmt::format("{} ({})", label, type)});
    return;
  }
  for (const auto& p : command.parameters) {
    if (p.key.find("function") == std::string::npos)
      continue;
    const bool torque = kind == "torque_vector" ||
                        (kind == "general_force" && p.key.find("torque") != std::string::npos);
    if (kind != "force_vector" && kind != "torque_vector" && kind != "general_force")
      continue;
    std::string function = expression_of(&p);
    if (!function.empty())
      variables.add_force(
          {std::move(function), torque ? kTorque : kForce, fmt::format("{} {}", label, p.key)});
  }
}

struct PlantCommand {
  PlantElement element;
  std::string written_name;  // the element's full name as the command writes it
  std::vector<Word> variables;
  const Command* command;
};

}  // namespace

bool is_adams_view_commands(std::string_view text) {
  static constexpr std::string_view kFirstWords[] = {"defaults", "model",    "data_element", "part",
                                                     "marker",   "variable", "plugin",       "if",
                                                     "color",    "view",     "file"};
  LineReader reader(text, "");
  while (reader.next_line()) {
    const std::string_view line = trim_blanks(reader.line());
    if (line.empty() || line.front() == '!')
      continue;
    std::size_t end = 0;
    while (end < line.size() && (is_ascii_letter(line[end]) || line[end] == '_'))
      ++end;
    if (end < line.size() && !is_blank(line[end]) && line[end] != '&')
      return false;
    const std::string word = ascii_lower(line.substr(0, end));
    return std::find(std::begin(kFirstWords), std::end(kFirstWords), word) != std::end(kFirstWords);
  }
  return false;
}

SourceContent read_adams_view_commands(std::string_view text, const std::string& file,
                                       const ReaderOptions& options,
                                       const std::vector<std::string>& pinput_elements,
                                       const std::vector<std::string>& poutput_elements,
                                       Diagnostics* diagnostics) {
  SourceContent content;
  content.format = "adams-view-commands";
  content.file = file;
  std::vector<Command> commands;
  for (auto& joined : join_commands(text, file))
    commands.push_back(parse_command(std::move(joined), file));

  std::string model;
  std::map<std::string, long> variables;  // full name (without the leading '.') -> line
  std::vector<PlantCommand> inputs, outputs, states;
  AdamsUnits units;
  bool have_units = false;
  AdamsVariables dimensions(
      [](std::string_view reference) { return std::string(without_root(trim_blanks(reference))); });
  for (const auto& command : commands) {
    const CommandView view(command, file);
    if (command.words == "model create") {
      if (const auto name = view.single("model_name"))
        model = std::string(without_root(name->text));
    } else if (command.words == "defaults units") {
      for (const auto& [key, member] :
           {std::pair{"length", &AdamsUnits::length}, std::pair{"time", &AdamsUnits::time},
            std::pair{"force", &AdamsUnits::force}, std::pair{"mass", &AdamsUnits::mass},
            std::pair{"angle", &AdamsUnits::angle}}) {
        if (const auto value = view.single(key)) {
          units.*member = value->text;
          units.where = view.start();
          have_units = true;
        }
      }
    } else if (command.words == "data_element create variable") {
      const auto name = view.single("variable_name");
      if (!name || without_root(name->text).empty()) {
        throw InputError(view.start(),
                         "this 'data_element create variable' command has no "
                         "'variable_name = ...'; expected the variable's name");
      }
      const std::string key(without_root(name->text));
      const long line = view.start().line;
      if (const auto [it, inserted] = variables.emplace(key, line); !inserted) {
        throw InputError(view.at(name->offset),
                         fmt::format("variable {} is created twice (lines {} and {})", name->text,
                                     it->second, line));
      }
      dimensions.add_variable(key, {expression_of(view.find("function")),
                                    fmt::format("variable {}", name->text), view.start()});
    } else if (command.words.rfind("force create direct ", 0) == 0) {
      add_force_components(command, view, dimensions);
    } else if (command.words == "data_element create plant input" ||
               command.words == "data_element create plant output" ||
               command.words == "data_element create plant state") {
      const std::string kind = command.words.substr(26);  // "input", "output", "state"
      const auto name = view.single(fmt::format("plant_{}_name", kind));
      PlantCommand plant;
      plant.element.id = view.adams_id();
      plant.element.name = name ? std::string(without_root(name->text)) : std::string();
      plant.written_name = name ? std::string(name->text) : std::string();
      plant.element.line = view.start().line;
      plant.element.label =
          fmt::format("{} (adams_id {}, line {})", name ? name->text : std::string("unnamed"),
                      plant.element.id, plant.element.line);
      plant.variables = view.require("variable_name").values;
      for (const auto& v : plant.variables) {
        if (without_root(v.text).empty())
          throw InputError(view.at(v.offset), "an empty variable name in the list");
      }
      plant.command = &command;
      (kind == "input" ? inputs : kind == "output" ? outputs : states).push_back(plant);
    }
  }
  if (have_units) {
    units.origin = "cmd defaults units";
    content.units = units;
  }

  // The names of the chosen plant element's variables, and what each measures (`input`: as a
  // plant input, else as a plant output).
  const auto names_of = [&](const std::vector<PlantCommand>& candidates, long wanted_id,
                            const std::vector<std::string>& element_names, const char* kind,
                            const char* option, bool input, std::vector<SignalDimension>* measures,
                            std::optional<PlantElement>* used) {
    std::vector<PlantElement> elements;
    for (const auto& c : candidates)
      elements.push_back(c.element);
    std::vector<std::string> names;
    const auto chosen =
        choose_plant_element(elements, wanted_id, element_names, kind, option, file);
    if (!chosen)
      return names;
    const PlantCommand& plant = candidates[*chosen];
    if (used != nullptr)
      *used = PlantElement{plant.element.id, plant.written_name, {}, plant.element.line};
    const CommandView view(*plant.command, file);
    for (const auto& v : plant.variables) {
      if (variables.count(std::string(without_root(v.text))) == 0) {
        warn(diagnostics, view.at(v.offset),
             fmt::format("{} lists the variable {}, which this file does not create; the name is "
                         "used as written",
                         plant.element.label, v.text));
      }
      names.push_back(view_name(v.text, model));
      if (measures != nullptr) {
        measures->push_back(input ? dimensions.input_dimension(v.text)
                                  : dimensions.output_dimension(v.text));
      }
    }
    return names;
  };
  content.model_name = model;
  content.input_names =
      names_of(inputs, options.pinput_id, pinput_elements, "plant input commands", "pinput_id",
               true, &content.input_dimensions, &content.pinput_used);
  content.output_names =
      names_of(outputs, options.poutput_id, poutput_elements, "plant output commands", "poutput_id",
               false, &content.output_dimensions, &content.poutput_used);
  content.state_names =
      names_of(states, 0, {}, "plant state commands", "(none)", false, nullptr, nullptr);
  return content;
}

}  // namespace rtmor
