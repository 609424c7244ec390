#include "io/adams_function_dimension.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <utility>

#include "io/number_token.hpp"
#include "support/ascii.hpp"

namespace rtmor {
namespace {

constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
// Deeper nesting than this is no plant export: refused rather than recursed into without bound.
constexpr int kMaxDepth = 64;

const std::pair<const char*, Dimension>* find_measure(std::string_view upper_name) {
  static const std::pair<const char*, Dimension> kMeasures[] = {
      {"DX", kLength},
      {"DY", kLength},
      {"DZ", kLength},
      {"DM", kLength},
      {"VX", kVelocity},
      {"VY", kVelocity},
      {"VZ", kVelocity},
      {"VM", kVelocity},
      {"VR", kVelocity},
      {"ACCX", kAcceleration},
      {"ACCY", kAcceleration},
      {"ACCZ", kAcceleration},
      {"ACCM", kAcceleration},
      {"FX", kForce},
      {"FY", kForce},
      {"FZ", kForce},
      {"FM", kForce},
      {"TX", kTorque},
      {"TY", kTorque},
      {"TZ", kTorque},
      {"TM", kTorque},
      {"AX", kAngle},
      {"AY", kAngle},
      {"AZ", kAngle},
      {"INCANG", kAngle},
      {"PHI", kAngle},
      {"THETA", kAngle},
      {"PSI", kAngle},
      {"YAW", kAngle},
      {"PITCH", kAngle},
      {"ROLL", kAngle},
      {"WX", kAngularRate},
      {"WY", kAngularRate},
      {"WZ", kAngularRate},
      {"WM", kAngularRate},
      {"WDTX", kAngularAcceleration},
      {"WDTY", kAngularAcceleration},
      {"WDTZ", kAngularAcceleration},
      {"WDTM", kAngularAcceleration},
  };
  for (const auto& m : kMeasures) {
    if (upper_name == m.first)
      return &m;
  }
  return nullptr;
}

// A part of an expression: a constant (a number, RTOD, PI, 90D) or a measure whose value is
// `scale` times the quantity in the model's units (angles in radians).
struct Quantity {
  bool ok = true;
  std::string reason;  // when !ok
  bool constant = false;
  double value = 0.0;  // of a constant
  Dimension dimension;
  double scale = 1.0;  // of a measure, > 0 (signs do not change a unit)
};

Quantity failed(std::string reason) {
  Quantity q;
  q.ok = false;
  q.reason = std::move(reason);
  return q;
}

Quantity constant(double value, Dimension dimension = kDimensionless) {
  Quantity q;
  q.constant = true;
  q.value = value;
  q.dimension = dimension;
  return q;
}

bool same_scale(double a, double b) {
  return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b));
}

Quantity add(Quantity a, const Quantity& b) {
  if (!a.ok)
    return a;
  if (!b.ok)
    return b;
  if (a.constant && b.constant)
    return constant(a.value + b.value, a.dimension == kDimensionless ? b.dimension : a.dimension);
  if (a.constant)
    return b;  // an offset in b's units
  if (b.constant)
    return a;
  if (!(a.dimension == b.dimension))
    return failed(
        fmt::format("adds a {} to a {}", dimension_name(a.dimension), dimension_name(b.dimension)));
  if (!same_scale(a.scale, b.scale))
    return failed(fmt::format("adds two {}s in different units", dimension_name(a.dimension)));
  return a;
}

Quantity multiply(const Quantity& a, const Quantity& b) {
  if (!a.ok)
    return a;
  if (!b.ok)
    return b;
  if (a.constant && b.constant)
    return constant(a.value * b.value, a.dimension * b.dimension);
  const Quantity* c = a.constant ? &a : b.constant ? &b : nullptr;
  if (c != nullptr && c->value == 0.0)
    return constant(0.0);
  Quantity q = a.constant ? b : a;
  if (c != nullptr) {
    q.scale *= std::abs(c->value);
    q.dimension = q.dimension * c->dimension;
    return q;
  }
  q.dimension = a.dimension * b.dimension;
  q.scale = a.scale * b.scale;
  return q;
}

Quantity divide(const Quantity& a, const Quantity& b) {
  if (!a.ok)
    return a;
  if (!b.ok)
    return b;
  if (b.constant && b.value == 0.0)
    return failed("divides by zero");
  if (a.constant && b.constant)
    return constant(a.value / b.value, a.dimension / b.dimension);
  if (a.constant && a.value == 0.0)
    return constant(0.0);
  Quantity q;
  q.dimension = a.dimension / b.dimension;
  q.scale = (a.constant ? std::abs(a.value) : a.scale) / (b.constant ? std::abs(b.value) : b.scale);
  return q;
}

Quantity raise(const Quantity& a, const Quantity& b) {
  if (!a.ok)
    return a;
  if (!b.ok)
    return b;
  if (!b.constant || !(b.dimension == kDimensionless) || b.value != std::round(b.value) ||
      std::abs(b.value) > 10.0)
    return failed("raises to a power that is not a whole number constant");
  const int k = static_cast<int>(b.value);
  if (a.constant)
    return constant(std::pow(a.value, k), power(a.dimension, k));
  Quantity q = a;
  q.dimension = power(a.dimension, k);
  q.scale = std::pow(a.scale, k);
  return q;
}

Quantity from_function_dimension(const FunctionDimension& f, std::string_view reference) {
  if (!f.dimension)
    return failed(fmt::format("reads VARVAL({}), whose dimension is unknown ({})",
                              std::string(reference), f.reason));
  Quantity q;
  q.dimension = *f.dimension;
  q.scale = f.degrees ? std::pow(1.0 / kRadiansPerDegree, f.dimension->angle) : 1.0;
  return q;
}

class Parser {
 public:
  Parser(std::string_view text, const VarvalDimension& varval, int depth)
      : t_(text), varval_(varval), depth_(depth) {}

  // The whole text as one expression.
  Quantity whole() {
    if (depth_ > kMaxDepth)
      return failed("is nested too deeply");
    Quantity q = sum();
    skip_blanks();
    if (q.ok && i_ < t_.size())
      return failed(fmt::format("has '{}' where an operator was expected", t_.substr(i_, 12)));
    return q;
  }

 private:
  void skip_blanks() {
    while (i_ < t_.size() && is_blank(t_[i_]))
      ++i_;
  }
  bool next_is(std::string_view s) {
    skip_blanks();
    return t_.substr(i_, s.size()) == s;
  }

  Quantity sum() {
    Quantity q = product();
    while (q.ok && (next_is("+") || next_is("-"))) {
      ++i_;
      q = add(q, product());
    }
    return q;
  }

  Quantity product() {
    Quantity q = unary();
    while (q.ok && ((next_is("*") && !next_is("**")) || next_is("/"))) {
      const bool times = t_[i_] == '*';
      ++i_;
      const Quantity r = unary();
      q = times ? multiply(q, r) : divide(q, r);
    }
    return q;
  }

  // Signs bind less tightly than `**` (Fortran: -x**2 is -(x**2)).
  Quantity unary() {
    if (next_is("+") || next_is("-")) {
      ++i_;
      if (++depth_ > kMaxDepth)
        return failed("is nested too deeply");
      Quantity q = unary();
      --depth_;
      if (q.constant && t_[i_ - 1] == '-')
        q.value = -q.value;
      return q;
    }
    Quantity q = primary();
    if (q.ok && next_is("**")) {
      i_ += 2;
      if (++depth_ > kMaxDepth)
        return failed("is nested too deeply");
      const Quantity k = unary();
      --depth_;
      q = raise(q, k);
    }
    return q;
  }

  Quantity number() {
    const std::size_t start = i_;
    while (i_ < t_.size() && (is_ascii_digit(t_[i_]) || t_[i_] == '.'))
      ++i_;
    if (i_ < t_.size() && (t_[i_] == 'E' || t_[i_] == 'e')) {
      std::size_t j = i_ + 1;
      if (j < t_.size() && (t_[j] == '+' || t_[j] == '-'))
        ++j;
      if (j < t_.size() && is_ascii_digit(t_[j])) {
        i_ = j;
        while (i_ < t_.size() && is_ascii_digit(t_[i_]))
          ++i_;
      }
    }
    const std::string_view digits = t_.substr(start, i_ - start);
    const auto parsed = parse_real_token(digits);  // locale-independent; "1.2.3" is refused
    if (!parsed || !std::isfinite(*parsed))
      return failed(fmt::format("has '{}', which is not a number", digits));
    const double value = *parsed;
    if (i_ < t_.size() && (t_[i_] == 'D' || t_[i_] == 'd')) {
      ++i_;
      if (i_ < t_.size() && (is_ascii_letter(t_[i_]) || is_ascii_digit(t_[i_]) || t_[i_] == '_'))
        return failed(fmt::format("has '{}', which is neither a number nor an angle in degrees",
                                  t_.substr(start, i_ + 1 - start)));
      return constant(value * kRadiansPerDegree, kAngle);
    }
    if (i_ < t_.size() && (is_ascii_letter(t_[i_]) || t_[i_] == '_'))
      return failed(
          fmt::format("has '{}', which is not a number", t_.substr(start, i_ + 1 - start)));
    return constant(value);
  }

  // The text of each argument of a call whose '(' is at i_, with i_ moved past its ')'.
  std::optional<std::vector<std::string_view>> arguments() {
    std::vector<std::string_view> args;
    int depth = 0;
    std::size_t start = i_ + 1;
    for (std::size_t j = i_; j < t_.size(); ++j) {
      const char c = t_[j];
      if (c == '(') {
        ++depth;
      } else if (c == ')') {
        if (--depth == 0) {
          args.push_back(trim_blanks(t_.substr(start, j - start)));
          i_ = j + 1;
          return args;
        }
      } else if (c == ',' && depth == 1) {
        args.push_back(trim_blanks(t_.substr(start, j - start)));
        start = j + 1;
      }
    }
    return std::nullopt;
  }

  Quantity primary() {
    skip_blanks();
    if (i_ == t_.size())
      return failed("ends where a value was expected");
    const char c = t_[i_];
    if (c == '(') {
      if (depth_ + 1 > kMaxDepth)
        return failed("is nested too deeply");
      ++i_;
      Parser inner(t_.substr(i_), varval_, depth_ + 1);
      Quantity q = inner.sum();
      i_ += inner.i_;
      if (!q.ok)
        return q;
      if (!next_is(")"))
        return failed("has a '(' without its ')'");
      ++i_;
      return q;
    }
    if (is_ascii_digit(c) || c == '.')
      return number();
    if (!is_ascii_letter(c))
      return failed(fmt::format("has '{}' where a value was expected", c));
    const std::size_t start = i_;
    while (i_ < t_.size() && (is_ascii_letter(t_[i_]) || is_ascii_digit(t_[i_]) || t_[i_] == '_'))
      ++i_;
    const std::string name = ascii_upper(t_.substr(start, i_ - start));
    if (!next_is("(")) {
      if (name == "RTOD")
        return constant(1.0 / kRadiansPerDegree);
      if (name == "DTOR")
        return constant(kRadiansPerDegree);
      if (name == "PI")
        return constant(std::numbers::pi);
      if (name == "TIME") {
        Quantity q;
        q.dimension = kTime;
        return q;
      }
      return failed(fmt::format("uses {}, which rtmor does not know the dimension of", name));
    }
    const auto args = arguments();
    if (!args)
      return failed(fmt::format("has a '(' after {} without its ')'", name));
    if (const auto* measure = find_measure(name)) {
      Quantity q;
      q.dimension = measure->second;
      return q;
    }
    if (name == "VARVAL" && args->size() == 1)
      return from_function_dimension(varval_((*args)[0]), (*args)[0]);
    if (name == "ABS" && args->size() == 1)
      return Parser((*args)[0], varval_, depth_ + 1).whole();
    return failed(fmt::format("uses {}, which rtmor does not know the dimension of", name));
  }

  std::string_view t_;
  const VarvalDimension& varval_;
  int depth_;
  std::size_t i_ = 0;
};

// `text` without enclosing parentheses that match each other: "(a + b)" -> "a + b", but
// "(a) + (b)" stays.
std::string_view strip_parentheses(std::string_view text) {
  for (;;) {
    text = trim_blanks(text);
    if (text.size() < 2 || text.front() != '(' || text.back() != ')')
      return text;
    int depth = 0;
    for (std::size_t j = 0; j < text.size(); ++j) {
      if (text[j] == '(')
        ++depth;
      else if (text[j] == ')' && --depth == 0 && j + 1 < text.size())
        return text;
    }
    text = text.substr(1, text.size() - 2);
  }
}

void collect_direct_terms(std::string_view text, std::vector<std::string>& out, int depth) {
  if (depth > kMaxDepth)
    return;
  text = strip_parentheses(text);
  // Split at the signs outside parentheses that are not an exponent's (1.0E-3); a leading sign
  // gives an empty first term.
  std::vector<std::string_view> terms;
  std::size_t start = 0;
  int level = 0;
  for (std::size_t j = 0; j < text.size(); ++j) {
    const char c = text[j];
    if (c == '(') {
      ++level;
    } else if (c == ')') {
      --level;
    } else if ((c == '+' || c == '-') && level == 0) {
      const bool exponent = j >= 2 && (text[j - 1] == 'E' || text[j - 1] == 'e') &&
                            (is_ascii_digit(text[j - 2]) || text[j - 2] == '.');
      if (!exponent) {
        terms.push_back(text.substr(start, j - start));
        start = j + 1;
      }
    }
  }
  terms.push_back(text.substr(start));
  if (terms.size() > 1) {
    for (const std::string_view term : terms)
      collect_direct_terms(term, out, depth + 1);
    return;
  }
  // One term: VARVAL(ref) exactly, ref without parentheses or commas.
  const std::string_view term = trim_blanks(text);
  const std::size_t open = term.find('(');
  if (open == std::string_view::npos || term.back() != ')' ||
      ascii_upper(trim_blanks(term.substr(0, open))) != "VARVAL")
    return;
  const std::string_view inside = trim_blanks(term.substr(open + 1, term.size() - open - 2));
  if (!inside.empty() && inside.find_first_of("(),") == std::string_view::npos)
    out.emplace_back(inside);
}

}  // namespace

FunctionDimension function_dimension(std::string_view expression, const VarvalDimension& varval) {
  FunctionDimension result;
  const std::string_view text = trim_blanks(expression);
  if (text.empty()) {
    result.reason = "there is no function";
    return result;
  }
  const Quantity q = Parser(text, varval, 0).whole();
  if (!q.ok) {
    result.reason = "the function " + q.reason;
    return result;
  }
  if (q.constant) {
    result.reason = "the function is a constant";
    return result;
  }
  if (same_scale(q.scale, 1.0)) {
    result.dimension = q.dimension;
    return result;
  }
  if (q.dimension.angle != 0 &&
      same_scale(q.scale, std::pow(1.0 / kRadiansPerDegree, q.dimension.angle))) {
    result.dimension = q.dimension;
    result.degrees = true;
    return result;
  }
  result.reason = fmt::format("the function scales a {} by {:.6g}, a unit rtmor does not name",
                              dimension_name(q.dimension), q.scale);
  return result;
}

std::vector<std::string> direct_varval_terms(std::string_view expression) {
  std::vector<std::string> out;
  collect_direct_terms(expression, out, 0);
  return out;
}

std::string function_unit(const FunctionDimension& f, const BaseUnits& base) {
  if (!f.dimension)
    return {};
  BaseUnits units = base;
  if (f.degrees)
    units.angle = "deg";
  return unit_text(*f.dimension, units);
}

}  // namespace rtmor
