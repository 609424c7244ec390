#include "io/matlab_script.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "io/number_token.hpp"
#include "model/identifiers.hpp"
#include "support/ascii.hpp"

namespace rtmor {
namespace {

bool is_newline(char c) {
  return c == '\n' || c == '\r';
}

// A position in the text that knows its line and column; advancing is O(1).
class Cursor {
 public:
  Cursor(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  bool eof() const { return pos_ >= text_.size(); }
  char peek(std::size_t ahead = 0) const {
    return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
  }
  bool starts_with(std::string_view s) const { return text_.substr(pos_, s.size()) == s; }
  void advance() {
    const char c = text_[pos_++];
    if (c == '\n' || (c == '\r' && peek() != '\n')) {
      ++line_;
      line_start_ = pos_;
    }
  }
  SourceLocation at() const { return {file_, line_, static_cast<long>(pos_ - line_start_ + 1)}; }
  [[noreturn]] void fail(const std::string& message) const { throw InputError(at(), message); }

  // The text of the current line, without its line end.
  std::string_view current_line() const {
    std::size_t end = text_.find_first_of("\r\n", line_start_);
    if (end == std::string_view::npos)
      end = text_.size();
    return text_.substr(line_start_, end - line_start_);
  }
  bool at_line_start() const {
    for (std::size_t i = line_start_; i < pos_; ++i) {
      if (!is_blank(text_[i]))
        return false;
    }
    return true;
  }

  struct Mark {
    std::size_t pos, line_start;
    long line;
  };
  Mark mark() const { return {pos_, line_start_, line_}; }
  void reset(const Mark& m) {
    pos_ = m.pos;
    line_start_ = m.line_start;
    line_ = m.line;
  }

 private:
  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0, line_start_ = 0;
  long line_ = 1;
};

void skip_to_line_end(Cursor& c) {
  while (!c.eof() && !is_newline(c.peek()))
    c.advance();
}

void skip_line_with_end(Cursor& c) {
  skip_to_line_end(c);
  if (c.peek() == '\r')
    c.advance();
  if (c.peek() == '\n')
    c.advance();
}

// At a '%': a block comment when `%{` is alone on its line (nesting), else a line comment. The
// cursor stops before the line end of the last comment line.
void skip_comment(Cursor& c) {
  if (c.starts_with("%{") && c.at_line_start() && trim_blanks(c.current_line()) == "%{") {
    const SourceLocation start = c.at();
    int depth = 0;
    while (!c.eof()) {
      const std::string_view line = trim_blanks(c.current_line());
      if (line == "%{")
        ++depth;
      if (line == "%}" && --depth == 0) {
        skip_to_line_end(c);
        return;
      }
      skip_line_with_end(c);
    }
    throw InputError(start, "block comment '%{' has no closing '%}'");
  }
  skip_to_line_end(c);
}

// At `...`: the rest of the line is a comment and the line continues on the next one.
void skip_continuation(Cursor& c) {
  skip_line_with_end(c);
}

// Blanks, comments and continuations, but not line ends.
void skip_blanks(Cursor& c, bool* saw_blank = nullptr) {
  while (!c.eof()) {
    if (is_blank(c.peek())) {
      c.advance();
    } else if (c.starts_with("...")) {
      skip_continuation(c);
    } else {
      return;
    }
    if (saw_blank != nullptr)
      *saw_blank = true;
  }
}

std::string read_string(Cursor& c) {
  const char quote = c.peek();
  const SourceLocation start = c.at();
  c.advance();
  std::string out;
  while (true) {
    if (c.eof() || is_newline(c.peek())) {
      throw InputError(start, fmt::format("string starting here has no closing {}", quote));
    }
    const char ch = c.peek();
    c.advance();
    if (ch == quote) {
      if (c.peek() == quote) {  // doubled quote: one quote character; no backslash escapes
        out.push_back(quote);
        c.advance();
        continue;
      }
      return out;
    }
    out.push_back(ch);
  }
}

std::string read_identifier(Cursor& c) {
  std::string out;
  while (is_identifier_char(c.peek())) {
    out.push_back(c.peek());
    c.advance();
  }
  return out;
}

// One number, or Inf/NaN, with an optional sign; `what` names it in messages ("A(2,3)").
double read_number(Cursor& c, const std::string& what) {
  const SourceLocation start = c.at();
  std::string token;
  if (c.peek() == '+' || c.peek() == '-') {
    token.push_back(c.peek());
    c.advance();
  }
  if (is_ascii_letter(c.peek())) {
    const std::string word = read_identifier(c);
    if (!is_non_finite_spelling(word)) {
      throw InputError(start, fmt::format("{}: unsupported expression '{}'; only numbers, Inf and "
                                          "NaN are read (the script is never evaluated)",
                                          what, word));
    }
    token += word;
  } else {
    while (is_ascii_digit(c.peek()) || (c.peek() == '.' && !c.starts_with("..."))) {
      token.push_back(c.peek());
      c.advance();
    }
    const char e = c.peek();
    if (e == 'e' || e == 'E' || e == 'd' || e == 'D') {
      token.push_back(e);
      c.advance();
      if (c.peek() == '+' || c.peek() == '-') {
        token.push_back(c.peek());
        c.advance();
      }
      while (is_ascii_digit(c.peek())) {
        token.push_back(c.peek());
        c.advance();
      }
    }
  }
  if (is_identifier_char(c.peek()) || (c.peek() == '.' && !c.starts_with("..."))) {
    throw InputError(c.at(), fmt::format("{}: unexpected '{}' straight after the number '{}'", what,
                                         c.peek(), token));
  }
  return finite_number(token, start, what);
}

bool ends_element(char ch) {
  return ch == '\0' || is_blank(ch) || is_newline(ch) || ch == ',' || ch == ';' || ch == ']' ||
         ch == '%';
}

Matrix read_matrix(Cursor& c, const std::string& name) {
  const SourceLocation start = c.at();
  c.advance();  // '['
  std::vector<double> values;
  Index rows = 0, cols = -1, in_row = 0;
  long row_line = 0;
  bool separated = true;  // a blank or comma since the last element
  const auto end_row = [&] {
    if (in_row == 0)
      return;  // empty rows are ignored
    if (cols < 0) {
      cols = in_row;
    } else if (in_row != cols) {
      throw InputError(
          {c.at().file, row_line, 0},
          fmt::format("{}: row {} has {} elements but row 1 has {}", name, rows + 1, in_row, cols));
    }
    ++rows;
    in_row = 0;
  };
  while (true) {
    bool saw_blank = false;
    skip_blanks(c, &saw_blank);
    if (saw_blank)
      separated = true;
    if (c.eof()) {
      throw InputError(start, fmt::format("{}: the matrix opened here has no closing ']': the file "
                                          "ends first (at line {}, column {}), so it was cut "
                                          "short or the ']' is missing",
                                          name, c.at().line, c.at().column));
    }
    const char ch = c.peek();
    if (ch == ']') {
      end_row();
      c.advance();
      break;
    }
    if (ch == ';' || is_newline(ch)) {
      end_row();
      c.advance();
      separated = true;
      continue;
    }
    if (ch == '%') {
      skip_comment(c);
      continue;
    }
    if (ch == ',') {
      c.advance();
      separated = true;
      continue;
    }
    const std::string element = fmt::format("{}({},{})", name, rows + 1, in_row + 1);
    if (!separated) {
      throw InputError(c.at(), fmt::format("{}: unsupported expression: '{}' after a value (the "
                                           "script is never evaluated; separate elements by "
                                           "blanks or commas)",
                                           element, ch));
    }
    if (ch == '+' || ch == '-') {
      const char next = c.peek(1);
      if (!(is_ascii_digit(next) || next == '.' || is_ascii_letter(next))) {
        throw InputError(c.at(), fmt::format("{}: unsupported expression: a '{}' with a blank "
                                             "after it is MATLAB's binary operator; write the "
                                             "sign next to the number",
                                             element, ch));
      }
    } else if (!is_ascii_digit(ch) && ch != '.' && !is_ascii_letter(ch)) {
      throw InputError(c.at(), fmt::format("{}: unexpected '{}' in a matrix", element, ch));
    }
    if (in_row == 0)
      row_line = c.at().line;
    values.push_back(read_number(c, element));
    ++in_row;
    separated = false;
    // After an element: a blank, a separator or the end, never an operator.
    if (!ends_element(c.peek()) && !c.starts_with("...")) {
      throw InputError(
          c.at(), fmt::format("{}: unsupported expression: '{}' after a value", element, c.peek()));
    }
    // `[1 - 2]`: a sign after blanks followed by a blank is binary minus.
    const auto before = c.mark();
    bool blank_after = false;
    skip_blanks(c, &blank_after);
    if ((c.peek() == '+' || c.peek() == '-') && (is_blank(c.peek(1)))) {
      throw InputError(c.at(), fmt::format("{}: unsupported expression: '{} ...' with blanks on "
                                           "both sides is MATLAB's binary operator; write the "
                                           "sign next to the number",
                                           element, c.peek()));
    }
    c.reset(before);
  }
  if (cols < 0)
    return Matrix(0, 0);
  Matrix m(rows, cols);
  for (Index i = 0; i < rows; ++i) {
    for (Index j = 0; j < cols; ++j)
      m(i, j) = values[static_cast<std::size_t>(i * cols + j)];
  }
  return m;
}

std::vector<std::string> read_cell(Cursor& c, const std::string& name) {
  const SourceLocation start = c.at();
  c.advance();  // '{'
  std::vector<std::string> out;
  while (true) {
    skip_blanks(c);
    if (c.eof()) {
      throw InputError(start, fmt::format("{}: the cell array opened here has no closing '}}': the "
                                          "file ends first (at line {}, column {})",
                                          name, c.at().line, c.at().column));
    }
    const char ch = c.peek();
    if (ch == '}') {
      c.advance();
      return out;
    }
    if (ch == ',' || ch == ';' || is_newline(ch)) {
      c.advance();
    } else if (ch == '%') {
      skip_comment(c);
    } else if (ch == '\'' || ch == '"') {
      out.push_back(read_string(c));
    } else {
      throw InputError(c.at(), fmt::format("{}: expected a quoted string in the cell array, "
                                           "found '{}'",
                                           name, ch));
    }
  }
}

// `zeros(r, c)` or `eye(n)` after the function name; `args` are whole numbers >= 0.
Matrix read_constructor(Cursor& c, const std::string& function, const std::string& name,
                        long long max_elements) {
  skip_blanks(c);
  if (c.peek() != '(')
    c.fail(fmt::format("{}: expected '(' after '{}'", name, function));
  c.advance();
  std::vector<long long> args;
  while (true) {
    skip_blanks(c);
    std::string digits;
    const SourceLocation at = c.at();
    while (is_ascii_digit(c.peek())) {
      digits.push_back(c.peek());
      c.advance();
    }
    const auto value = parse_integer_token(digits);
    if (!value || *value > 1000000)
      throw InputError(
          at, fmt::format("{}: expected a size (a whole number) in {}(...)", name, function));
    args.push_back(*value);
    skip_blanks(c);
    if (c.peek() == ',') {
      c.advance();
      continue;
    }
    if (c.peek() == ')') {
      c.advance();
      break;
    }
    c.fail(fmt::format("{}: expected ',' or ')' in {}(...)", name, function));
  }
  const auto rows = static_cast<Index>(args[0]);
  const auto cols = static_cast<Index>(args.size() > 1 ? args[1] : args[0]);
  if (args.size() > 2)
    c.fail(fmt::format("{}: {}(...) takes one or two sizes", name, function));
  if (static_cast<double>(rows) * static_cast<double>(cols) > static_cast<double>(max_elements)) {
    c.fail(fmt::format("{}: {}x{} is larger than the limit of {} elements", name, rows, cols,
                       max_elements));
  }
  if (function == "zeros")
    return Matrix::Zero(rows, cols);
  return Matrix::Identity(rows, cols);
}

bool at_statement_end(Cursor& c) {
  const char ch = c.peek();
  return c.eof() || ch == ';' || ch == ',' || is_newline(ch) || ch == '%';
}

// Skips the rest of a statement MATLAB-aware: strings (a quote after an identifier character,
// `)`, `]`, `}`, `.` or another quote is the transpose operator), comments, continuations and
// brackets; stops at `;`, `,` or a line end outside brackets.
void skip_statement(Cursor& c) {
  int depth = 0;
  char previous = ' ';
  while (!c.eof()) {
    const char ch = c.peek();
    if (ch == '%') {
      skip_comment(c);
      continue;
    }
    if (c.starts_with("...")) {
      skip_continuation(c);
      continue;
    }
    if (ch == '\'' || ch == '"') {
      const bool transpose =
          ch == '\'' && (is_identifier_char(previous) || previous == ')' || previous == ']' ||
                         previous == '}' || previous == '.' || previous == '\'');
      if (!transpose) {
        read_string(c);
        previous = '"';
        continue;
      }
    }
    if (ch == '(' || ch == '[' || ch == '{') {
      ++depth;
    } else if ((ch == ')' || ch == ']' || ch == '}') && depth > 0) {
      --depth;
    } else if (depth == 0 && (ch == ';' || ch == ',' || is_newline(ch))) {
      return;
    }
    previous = ch;
    c.advance();
  }
}

}  // namespace

std::vector<MatlabAssignment> parse_matlab_assignments(
    std::string_view text, const std::string& file, MatlabMode mode,
    const std::function<bool(const std::string&)>& must_parse, Diagnostics* diagnostics,
    long long max_elements) {
  Cursor c(text, file);
  std::vector<MatlabAssignment> out;
  while (true) {
    // Between statements: blanks, line ends, separators, comments.
    skip_blanks(c);
    if (c.eof())
      break;
    const char ch = c.peek();
    if (ch == ';' || ch == ',' || is_newline(ch)) {
      c.advance();
      continue;
    }
    if (ch == '%') {
      skip_comment(c);
      continue;
    }
    const auto statement = c.mark();
    const SourceLocation where = c.at();
    std::string name;
    bool assignment = false;
    if (is_ascii_letter(ch)) {
      name = read_identifier(c);
      skip_blanks(c);
      assignment = c.peek() == '=' && c.peek(1) != '=';
    }
    if (!assignment) {
      if (mode == MatlabMode::kStrict) {
        throw InputError(where,
                         "expected an assignment such as 'A = [ ... ];' (only "
                         "assignments of numbers, matrices and strings are read)");
      }
      c.reset(statement);
      skip_statement(c);
      continue;
    }
    c.advance();  // '='
    try {
      skip_blanks(c);
      MatlabAssignment a;
      a.name = name;
      a.where = where;
      const char v = c.peek();
      bool supported = true;
      if (v == '[') {
        a.matrix = read_matrix(c, name);
      } else if (v == '{') {
        a.kind = MatlabAssignment::Kind::kStrings;
        a.strings = read_cell(c, name);
      } else if (v == '\'' || v == '"') {
        a.kind = MatlabAssignment::Kind::kString;
        a.text = read_string(c);
      } else if (is_ascii_letter(v)) {
        const auto before = c.mark();
        const std::string word = read_identifier(c);
        if (word == "zeros" || word == "eye") {
          a.matrix = read_constructor(c, word, name, max_elements);
        } else if (is_non_finite_spelling(word)) {
          c.reset(before);
          a.matrix = Matrix::Constant(1, 1, read_number(c, name));
        } else {
          supported = false;  // a call or an expression: never evaluated
        }
      } else if (is_ascii_digit(v) || v == '.' || v == '+' || v == '-') {
        a.matrix = Matrix::Constant(1, 1, read_number(c, name));
      } else {
        supported = false;
      }
      skip_blanks(c);
      if (supported && !at_statement_end(c)) {
        throw InputError(c.at(), fmt::format("{}: unsupported expression: '{}' after the value "
                                             "(the script is never evaluated)",
                                             name, c.peek()));
      }
      if (!supported) {
        if (mode == MatlabMode::kStrict) {
          throw InputError(where, fmt::format("{}: unsupported value; expected a matrix [ ... ], "
                                              "a number, a string, a cell array of strings, "
                                              "zeros(r,c) or eye(n)",
                                              name));
        }
        c.reset(statement);
        skip_statement(c);
        continue;
      }
      out.push_back(std::move(a));
    } catch (const InputError& error) {
      if (mode == MatlabMode::kStrict || (must_parse && must_parse(name)))
        throw;
      warn(diagnostics, error.where(),
           fmt::format("statement skipped: {} (not a value rtmor needs)", error.message()));
      c.reset(statement);
      skip_statement(c);
    }
  }
  return out;
}

namespace {

// The names and the sample time a MATLAB script model may set besides A, B, C, D.
bool is_model_value(const std::string& key, const MatlabAssignment& a) {
  if (key == "input_names" || key == "output_names" || key == "state_names")
    return a.kind == MatlabAssignment::Kind::kStrings;
  return key == "sample_time" && a.kind == MatlabAssignment::Kind::kMatrix && a.matrix.size() == 1;
}

}  // namespace

SourceContent read_matlab_script(std::string_view text, const std::string& file,
                                 const ReaderOptions& options, Diagnostics* diagnostics) {
  SourceContent content;
  content.format = "matlab-script";
  content.file = file;
  const auto assignments = parse_matlab_assignments(text, file, MatlabMode::kStrict, nullptr,
                                                    diagnostics, options.max_matrix_elements);
  std::map<std::string, SourceLocation> assigned;  // names and sample_time, lower case
  for (const auto& a : assignments) {
    const std::string key = ascii_lower(a.name);
    const int index = model_matrix_index(options, a.name);
    if (index >= 0 && a.kind == MatlabAssignment::Kind::kMatrix) {
      if (content.matrices[static_cast<std::size_t>(index)]) {
        throw InputError(
            a.where,
            fmt::format("{} is assigned a second time (first at line {})", model_matrix_name(index),
                        content.matrix_locations[static_cast<std::size_t>(index)].line));
      }
      content.matrices[static_cast<std::size_t>(index)] = a.matrix;
      content.matrix_locations[static_cast<std::size_t>(index)] = a.where;
    } else if (is_model_value(key, a)) {
      // A value given twice: MATLAB would keep the last, but a model file that says two things
      // is refused rather than read by a rule the writer may not have meant.
      const auto [first, inserted] = assigned.emplace(key, a.where);
      if (!inserted) {
        throw InputError(a.where, fmt::format("{} is assigned a second time (first at line {})",
                                              a.name, first->second.line));
      }
      if (key == "input_names") {
        content.input_names = a.strings;
      } else if (key == "output_names") {
        content.output_names = a.strings;
      } else if (key == "state_names") {
        content.state_names = a.strings;
      } else {
        content.sample_time = a.matrix(0, 0);
      }
    } else {
      warn(diagnostics, a.where, fmt::format("'{}' is not part of the model; ignored", a.name));
    }
  }
  return content;
}

namespace {

void append_matrix(fmt::memory_buffer& out, const char* name, const Matrix& m) {
  if (m.rows() == 0 || m.cols() == 0) {
    fmt::format_to(std::back_inserter(out), "{} = zeros({}, {});\n", name, m.rows(), m.cols());
    return;
  }
  fmt::format_to(std::back_inserter(out), "{} = [\n", name);
  for (Index i = 0; i < m.rows(); ++i) {
    for (Index j = 0; j < m.cols(); ++j)
      fmt::format_to(std::back_inserter(out), "{}{:.17g}", j == 0 ? "  " : " ", m(i, j));
    fmt::format_to(std::back_inserter(out), "\n");
  }
  fmt::format_to(std::back_inserter(out), "];\n");
}

// A cell array of single-quoted strings: a quote is doubled, every other character is itself
// (MATLAB and Octave have no escapes in single quotes). A line break cannot be written that
// way; the names a model holds never have one (validate refuses control characters), and a
// name that does anyway is refused rather than written into a script that does not parse.
void append_names(fmt::memory_buffer& out, const char* name,
                  const std::vector<std::string>& names) {
  for (const auto& n : names) {
    if (const auto problem = signal_name_problem(n))
      throw InputError({}, fmt::format("the name '{}' cannot be written into a MATLAB script: {}",
                                       printable_name(n), *problem));
  }
  fmt::format_to(std::back_inserter(out), "{} = {{", name);
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::string quoted;
    for (char ch : names[i]) {
      quoted.push_back(ch);
      if (ch == '\'')
        quoted.push_back('\'');
    }
    fmt::format_to(std::back_inserter(out), "{}'{}'", i == 0 ? "" : "; ", quoted);
  }
  fmt::format_to(std::back_inserter(out), "}};\n");
}

}  // namespace

std::string format_matlab_script(const StateSpace& model) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out),
                 "% rtmor model: x' = A x + B u, y = C x + D u ({} states, {} inputs, {} "
                 "outputs)\n",
                 model.states(), model.inputs(), model.outputs());
  fmt::format_to(std::back_inserter(out), "% units: time {}, length {}\n", model.units.time,
                 model.units.length);
  append_matrix(out, "A", model.A);
  append_matrix(out, "B", model.B);
  append_matrix(out, "C", model.C);
  append_matrix(out, "D", model.D);
  fmt::format_to(std::back_inserter(out), "sample_time = {:.17g};\n", model.sample_time);
  append_names(out, "input_names", model.input_names);
  append_names(out, "output_names", model.output_names);
  append_names(out, "state_names", model.state_names);
  return fmt::to_string(out);
}

}  // namespace rtmor
