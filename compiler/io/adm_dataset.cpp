#include "io/adm_dataset.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <utility>

#include "io/number_token.hpp"
#include "io/plant_elements.hpp"
#include "io/text_lines.hpp"
#include "support/ascii.hpp"

namespace rtmor {
namespace {

// `KEYWORD/` at the start of a (trimmed) line: letters and underscores, then a slash.
std::size_t keyword_length(std::string_view line) {
  std::size_t i = 0;
  while (i < line.size() && (is_ascii_letter(line[i]) || line[i] == '_'))
    ++i;
  return (i > 0 && i < line.size() && line[i] == '/') ? i : 0;
}

struct Argument {
  std::string key;  // upper case
  std::vector<std::string> values;
  long column = 0;
};

struct Statement {
  std::string keyword;  // upper case
  long id = 0;
  std::string view_name;  // from the adams_view_name comment before it
  std::vector<Argument> arguments;
  long line = 0;
};

// The end of the item that starts at `start`: the next ',' or '\' outside parentheses (a
// function's arguments, `DX(9, 10)`, stay in their item; VFORCE and GFORCE end each component's
// function with '\').
std::size_t item_end(std::string_view text, std::size_t start) {
  int depth = 0;
  for (std::size_t i = start; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '(')
      ++depth;
    else if (c == ')' && depth > 0)
      --depth;
    else if ((c == ',' || c == '\\') && depth == 0)
      return i;
  }
  return text.size();
}

// Splits the argument text (after `KEYWORD/id`, continuation lines joined with ',') into
// `KEY = v1, v2, ...` groups: an item without `=` continues the previous key's list.
void parse_arguments(std::string_view text, Statement& statement) {
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = item_end(text, start);
    const std::string_view item = trim_blanks(text.substr(start, comma - start));
    if (!item.empty()) {
      const std::size_t eq = item.find('=');
      if (eq != std::string_view::npos) {
        Argument a;
        a.key = ascii_upper(trim_blanks(item.substr(0, eq)));
        a.values.emplace_back(trim_blanks(item.substr(eq + 1)));
        a.column = static_cast<long>(start + 1);
        statement.arguments.push_back(std::move(a));
      } else if (!statement.arguments.empty()) {
        statement.arguments.back().values.emplace_back(item);
      } else {
        Argument a;
        a.key = ascii_upper(item);
        a.column = static_cast<long>(start + 1);
        statement.arguments.push_back(std::move(a));
      }
    }
    start = comma + 1;
  }
}

const Argument* find_argument(const Statement& s, std::string_view key) {
  for (const auto& a : s.arguments) {
    // Adams accepts abbreviations of argument names (VAR for VARIABLES).
    if (a.key == key || (a.key.size() >= 3 && key.substr(0, a.key.size()) == a.key))
      return &a;
  }
  return nullptr;
}

std::vector<Statement> scan_statements(std::string_view text, const std::string& file) {
  LineReader reader(text, file);
  std::vector<Statement> statements;
  std::string pending_name;
  std::string arguments;
  reader.next_line();  // the title
  const auto finish = [&] {
    if (!statements.empty())
      parse_arguments(arguments, statements.back());
    arguments.clear();
  };
  while (reader.next_line()) {
    const std::string_view line = trim_blanks(reader.line());
    if (line.empty())
      continue;
    if (line.front() == '!') {
      const std::size_t key = line.find("adams_view_name='");
      if (key != std::string_view::npos) {
        const std::size_t begin = key + 17;
        const std::size_t end = line.find('\'', begin);
        if (end == std::string_view::npos) {
          reader.fail(static_cast<long>(begin), "adams_view_name has no closing quote");
        }
        pending_name = std::string(line.substr(begin, end - begin));
      }
      continue;
    }
    if (line.front() == ',') {  // continuation of the current statement
      arguments += std::string(line);
      continue;
    }
    const std::size_t length = keyword_length(line);
    finish();
    if (length == 0)
      continue;  // not a statement we recognize (e.g. END)
    Statement s;
    s.keyword = ascii_upper(line.substr(0, length));
    s.line = reader.line_number();
    std::string_view rest = line.substr(length + 1);
    std::size_t digits = 0;
    while (digits < rest.size() && is_ascii_digit(rest[digits]))
      ++digits;
    if (digits > 0) {
      const auto id = parse_integer_token(rest.substr(0, std::min<std::size_t>(digits, 12)));
      s.id = id ? static_cast<long>(*id) : 0;
    }
    rest.remove_prefix(digits);
    arguments = std::string(rest);
    s.view_name = std::move(pending_name);
    pending_name.clear();
    statements.push_back(std::move(s));
  }
  finish();
  return statements;
}

std::vector<long> variable_ids(const Statement& s, const std::string& file) {
  const Argument* list = find_argument(s, "VARIABLES");
  if (list == nullptr) {
    throw InputError({file, s.line, 0},
                     fmt::format("{}/{} has no VARIABLES = list", s.keyword, s.id));
  }
  std::vector<long> ids;
  for (const auto& v : list->values) {
    const auto id = parse_integer_token(v);
    if (!id || *id < 1 || *id > 1000000000) {
      throw InputError({file, s.line, 0},
                       fmt::format("{}/{}: VARIABLES lists '{}'; expected a VARIABLE id (a whole "
                                   "number >= 1)",
                                   s.keyword, s.id, v));
    }
    ids.push_back(static_cast<long>(*id));
  }
  return ids;
}

// The expression of the argument `key` (FUNCTION, FX, ...), empty when absent. An expression
// has no comma outside parentheses, so its items are the pieces of one expression that a
// continuation line broke (`, FUNCTION = RTOD*` then `, INCANG(10, 11, 12)`): joined with a blank.
std::string expression_of(const Statement& s, std::string_view key) {
  const Argument* a = find_argument(s, key);
  if (a == nullptr)
    return {};
  std::string text;
  for (const auto& v : a->values)
    text += (text.empty() ? "" : " ") + v;
  return text;
}

// A flag such as TRANSLATION, or an abbreviation of it (3 letters at least, as Adams accepts):
// an item without '=', which parse_arguments keeps as a key of its own at the start of the list
// and as a further value of the argument before it elsewhere (`J = 11, TRANSLATION`).
bool has_flag(const Statement& s, std::string_view flag) {
  const auto matches = [&](std::string_view word) {
    const std::string upper = ascii_upper(word);
    return upper.size() >= 3 && flag.substr(0, upper.size()) == upper;
  };
  for (const auto& a : s.arguments) {
    if (a.values.empty() && matches(a.key))
      return true;
    for (std::size_t k = 1; k < a.values.size(); ++k) {
      if (matches(a.values[k]))
        return true;
    }
  }
  return false;
}

// The force and torque components of the dataset's force elements whose functions can apply a
// plant input (io/adams_variable_dimensions.hpp).
void add_force_components(const Statement& s, AdamsVariables& variables) {
  const auto add = [&](std::string_view key, const Dimension& dimension, std::string label) {
    std::string function = expression_of(s, key);
    if (!function.empty())
      variables.add_force({std::move(function), dimension, std::move(label)});
  };
  if (s.keyword == "SFORCE") {
    // TRANSLATION or ROTATION says what the single component is; without either it is not known.
    if (has_flag(s, "ROTATION"))
      add("FUNCTION", kTorque, fmt::format("SFORCE/{} (rotation)", s.id));
    else if (has_flag(s, "TRANSLATION"))
      add("FUNCTION", kForce, fmt::format("SFORCE/{} (translation)", s.id));
  } else if (s.keyword == "VFORCE" || s.keyword == "VTORQUE" || s.keyword == "GFORCE") {
    for (const char* key : {"FX", "FY", "FZ"}) {
      if (s.keyword != "VTORQUE")
        add(key, kForce, fmt::format("{}/{} {}", s.keyword, s.id, key));
    }
    for (const char* key : {"TX", "TY", "TZ"}) {
      if (s.keyword != "VFORCE")
        add(key, kTorque, fmt::format("{}/{} {}", s.keyword, s.id, key));
    }
  }
}

// The one of `candidates` to use (io/plant_elements.hpp), nullptr when there are none.
const Statement* choose(const std::vector<const Statement*>& candidates, long wanted_id,
                        const std::vector<std::string>& element_names, const char* keyword,
                        const char* option, const std::string& file) {
  std::vector<PlantElement> elements;
  for (const auto* s : candidates) {
    elements.push_back(
        {s->id, s->view_name, fmt::format("{}/{} '{}'", keyword, s->id, s->view_name), s->line});
  }
  const auto chosen = choose_plant_element(elements, wanted_id, element_names,
                                           fmt::format("{} statements", keyword), option, file);
  return chosen ? candidates[*chosen] : nullptr;
}

}  // namespace

bool is_adm_dataset(std::string_view text) {
  LineReader reader(text, "");
  reader.next_line();  // the title
  // The first line after the title that is neither blank nor a comment decides.
  while (reader.next_line()) {
    const std::string_view line = trim_blanks(reader.line());
    if (line.empty() || line.front() == '!')
      continue;
    return keyword_length(line) > 0;
  }
  return false;
}

SourceContent read_adm_dataset(std::string_view text, const std::string& file,
                               const ReaderOptions& options,
                               const std::vector<std::string>& pinput_elements,
                               const std::vector<std::string>& poutput_elements,
                               Diagnostics* diagnostics) {
  SourceContent content;
  content.format = "adm-dataset";
  content.file = file;
  const auto statements = scan_statements(text, file);
  {
    // Adams View writes the model's name into the title: `Adams View model name: PLANT`.
    LineReader title(text, file);
    title.next_line();
    constexpr std::string_view kModelName = "Adams View model name:";
    const std::string_view line = trim_blanks(title.line());
    if (line.substr(0, kModelName.size()) == kModelName)
      content.model_name = std::string(trim_blanks(line.substr(kModelName.size())));
  }
  std::map<long, const Statement*> variables;
  std::vector<const Statement*> pinputs, poutputs, pstates;
  // Adams refuses a statement id given twice; taking one of them would be a guess.
  std::map<std::pair<std::string, long>, long> first_line;
  const Statement* units_statement = nullptr;
  AdamsVariables dimensions([](std::string_view reference) {
    const auto id = parse_integer_token(trim_blanks(reference));
    return id ? std::to_string(*id) : std::string(trim_blanks(reference));
  });
  for (const auto& s : statements) {
    if (s.keyword == "VARIABLE") {
      dimensions.add_variable(
          std::to_string(s.id),
          {expression_of(s, "FUNCTION"), fmt::format("VARIABLE/{}", s.id), {file, s.line, 0}});
    }
    add_force_components(s, dimensions);
    if (s.keyword == "VARIABLE" || s.keyword == "PINPUT" || s.keyword == "POUTPUT" ||
        s.keyword == "PSTATE") {
      const auto [first, inserted] = first_line.emplace(std::pair{s.keyword, s.id}, s.line);
      if (!inserted) {
        throw InputError({file, s.line, 0}, fmt::format("{}/{} is defined twice (first at line {})",
                                                        s.keyword, s.id, first->second));
      }
    }
    if (s.keyword == "VARIABLE") {
      variables.emplace(s.id, &s);
    } else if (s.keyword == "PINPUT") {
      pinputs.push_back(&s);
    } else if (s.keyword == "POUTPUT") {
      poutputs.push_back(&s);
    } else if (s.keyword == "PSTATE") {
      pstates.push_back(&s);
    } else if (s.keyword == "UNITS") {
      if (units_statement != nullptr) {
        throw InputError({file, s.line, 0}, fmt::format("UNITS/ is given twice (first at line {})",
                                                        units_statement->line));
      }
      units_statement = &s;
      AdamsUnits units;
      units.where = {file, s.line, 0};
      units.origin = "adm UNITS";
      for (const auto& a : s.arguments) {
        const std::string value = a.values.empty() ? std::string() : ascii_upper(a.values.front());
        if (a.key == "FORCE")
          units.force = value;
        else if (a.key == "MASS")
          units.mass = value;
        else if (a.key == "LENGTH")
          units.length = value;
        else if (a.key == "TIME")
          units.time = value;
      }
      content.units = units;
    }
  }
  const auto names_of = [&](const Statement& s) {
    std::vector<std::string> names;
    for (long id : variable_ids(s, file)) {
      const auto it = variables.find(id);
      if (it == variables.end()) {
        throw InputError({file, s.line, 0},
                         fmt::format("{}/{} lists VARIABLE/{}, which the file does not define",
                                     s.keyword, s.id, id));
      }
      const Statement& v = *it->second;
      names.push_back(v.view_name.empty() ? fmt::format("VARIABLE_{}", id) : v.view_name);
      if (v.view_name.empty()) {
        warn(diagnostics, {file, v.line, 0},
             fmt::format("VARIABLE/{} has no adams_view_name comment; named VARIABLE_{}", id, id));
      }
    }
    return names;
  };
  if (const auto* s =
          choose(pinputs, options.pinput_id, pinput_elements, "PINPUT", "pinput_id", file)) {
    content.input_names = names_of(*s);
    content.pinput_used = PlantElement{s->id, s->view_name, {}, s->line};
    for (long id : variable_ids(*s, file))
      content.input_dimensions.push_back(dimensions.input_dimension(std::to_string(id)));
  }
  if (const auto* s =
          choose(poutputs, options.poutput_id, poutput_elements, "POUTPUT", "poutput_id", file)) {
    content.output_names = names_of(*s);
    content.poutput_used = PlantElement{s->id, s->view_name, {}, s->line};
    for (long id : variable_ids(*s, file))
      content.output_dimensions.push_back(dimensions.output_dimension(std::to_string(id)));
  }
  if (const auto* s = choose(pstates, 0, {}, "PSTATE", "(none)", file))
    content.state_names = names_of(*s);
  return content;
}

}  // namespace rtmor
