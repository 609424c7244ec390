#include "io/fortran_format.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "io/number_token.hpp"
#include "support/ascii.hpp"

namespace rtmor {
namespace {

// Reads an unsigned decimal integer at text[i...], advancing i past all its digits; -1 when there
// is none. A value above kSaturated reads as kSaturated, which every limit below refuses, so a
// count of 99999999 is reported as too large rather than as missing.
constexpr long kSaturated = 1000000000;
long read_count(std::string_view text, std::size_t& i) {
  if (i >= text.size() || !is_ascii_digit(text[i]))
    return -1;
  long value = 0;
  while (i < text.size() && is_ascii_digit(text[i])) {
    value = std::min(kSaturated, value * 10 + (text[i] - '0'));
    ++i;
  }
  return value;
}

// Largest field width, number of decimals and scale factor: no real file comes near, and a
// larger one only shifts every value out of the range of a double.
constexpr long kMaxWidth = 1000;
// Largest repeat count (fields per record).
constexpr long kMaxRepeat = 100000;

// "17" or, for a saturated count, "more than 999999999"; for messages.
std::string count_text(long value) {
  return value >= kSaturated ? fmt::format("more than {}", kSaturated - 1)
                             : fmt::format("{}", value);
}

// The last record of the file stops before the end of a field that is still to be read, and no
// line end follows. A short record that ends with a line end is padded with blanks (editors strip
// trailing blanks); without one, the record was cut off where the file was cut. Reading the field
// padded would turn `-2.00000000000000000E+00` cut to `-2.000` into -0.2 under 1P, and leave
// the matrices after it out, so the file is refused at the point where it ends.
[[noreturn]] void fail_cut_record(const LineReader& reader, const FortranField& field,
                                  const std::string& format_text, std::string_view record,
                                  std::size_t start, const std::string& element) {
  const long first = static_cast<long>(start + 1);
  const long last = static_cast<long>(start) + field.width;
  const long end_column = static_cast<long>(record.size() + 1);
  if (start < record.size()) {
    reader.fail(end_column,
                fmt::format("the file ends inside the field of {} (columns {}-{}, only {} of its "
                            "{} characters present, no line end): the file was cut short",
                            element, first, last, record.size() - start, field.width));
  }
  reader.fail(end_column, fmt::format("the file ends inside a record, before the field of {} "
                                      "(columns {}-{} of {}): the file was cut short",
                                      element, first, last, format_text));
}

}  // namespace

FortranFormat parse_fortran_format(std::string_view text, const SourceLocation& where) {
  std::string compact;  // blanks are not significant inside a format
  for (char c : text) {
    if (c != ' ' && c != '\t')
      compact.push_back(ascii_upper(c));
  }
  const auto unsupported = [&](const std::string& why) -> FortranFormat {
    throw InputError(where, fmt::format("unsupported format '{}': {}; expected a list of "
                                        "descriptors such as (1P3E25.17), (8F8.5), (6I10) or "
                                        "( 1I8, 3E22.14 )",
                                        text, why));
  };
  if (compact.size() < 3 || compact.front() != '(' || compact.back() != ')')
    return unsupported("a format is enclosed in parentheses");
  const std::string_view body = std::string_view(compact).substr(1, compact.size() - 2);
  FortranFormat format;
  format.text = std::string(text);
  std::size_t i = 0;
  int scale = 0;   // the kP in force
  int column = 0;  // where the next field starts
  while (true) {
    if (i >= body.size()) {
      return unsupported(format.fields.empty() ? "no edit descriptor"
                                               : "a comma or scale factor with no descriptor "
                                                 "after it");
    }
    const std::size_t item_start = i;
    const long count = read_count(body, i);
    if (i < body.size() && body[i] == 'P') {  // scale factor kP (k may be signed in Fortran)
      if (count < 0)
        return unsupported("a scale factor needs its count, as in 1P");
      if (count > kMaxWidth) {
        return unsupported(fmt::format("the scale factor {}P is above the limit of {}",
                                       count_text(count), kMaxWidth));
      }
      scale = static_cast<int>(count);
      ++i;
      if (i < body.size() && body[i] == ',')  // `1P,3E25.17` as well as `1P3E25.17`
        ++i;
      continue;
    }
    if (count > kMaxRepeat) {
      return unsupported(
          fmt::format("the repeat count {} is above the limit of {} fields per "
                      "record",
                      count_text(count), kMaxRepeat));
    }
    const long repeat = count < 0 ? 1 : count;
    if (repeat < 1)
      return unsupported("the repeat count must be at least 1");
    if (i >= body.size())
      return unsupported("no edit descriptor after the repeat count");
    FortranField field;
    field.kind = body[i];
    if (field.kind != 'E' && field.kind != 'D' && field.kind != 'F' && field.kind != 'G' &&
        field.kind != 'I') {
      return unsupported(fmt::format("descriptor '{}' is not one of E, D, F, G, I", body[i]));
    }
    ++i;
    const long width = read_count(body, i);
    if (width < 1)
      return unsupported("the field width is missing");
    if (width > kMaxWidth) {
      return unsupported(fmt::format("the field width {} is above the limit of {} characters",
                                     count_text(width), kMaxWidth));
    }
    field.width = static_cast<int>(width);
    if (field.kind != 'I') {
      if (i >= body.size() || body[i] != '.')
        return unsupported("a real descriptor needs its decimals, as in E25.17");
      ++i;
      const long decimals = read_count(body, i);
      if (decimals < 0)
        return unsupported("the number of decimals is missing");
      if (decimals > kMaxWidth) {
        return unsupported(fmt::format("the number of decimals {} is above the limit of {}",
                                       count_text(decimals), kMaxWidth));
      }
      field.decimals = static_cast<int>(decimals);
      field.scale = scale;
      if (i < body.size() && body[i] == 'E') {  // Ew.dEe: exponent width, irrelevant on input
        ++i;
        if (read_count(body, i) < 0)
          return unsupported("the exponent width after 'E' is missing");
      }
    }
    if (static_cast<long>(format.fields.size()) + repeat > kMaxRepeat) {
      return unsupported(
          fmt::format("the list holds more than {} fields per record in all", kMaxRepeat));
    }
    for (long r = 0; r < repeat; ++r) {
      field.start = column;
      format.fields.push_back(field);
      column += field.width;
    }
    if (i == body.size())
      return format;
    if (body[i] != ',') {
      return unsupported(fmt::format("expected ',' or ')' after the descriptor {}, found '{}'",
                                     body.substr(item_start, i - item_start), body[i]));
    }
    ++i;
  }
}

FieldValue read_fortran_field(std::string_view characters, const FortranField& format) {
  std::string text;  // Fortran's blank rule BN: blanks inside the field do not count
  for (char c : characters) {
    if (c != ' ' && c != '\t')
      text.push_back(c);
  }
  if (text.empty())
    return {FieldStatus::kBlank, 0.0, false};
  if (text.find_first_not_of('*') == std::string::npos)
    return {FieldStatus::kOverflow, 0.0, false};
  if (format.kind == 'I') {
    const auto value = parse_integer_token(text);
    if (!value)
      return {};
    return {FieldStatus::kValue, static_cast<double>(*value), false};
  }
  if (is_non_finite_spelling(text))
    return {FieldStatus::kNonFinite, parse_free_number(text).value, false};

  // [+-] digits [. digits] | [+-] . digits, then [E|D|Q]? [+-]? digits
  std::size_t i = 0;
  std::string mantissa;
  if (text[i] == '+' || text[i] == '-')
    mantissa.push_back(text[i++]);
  std::size_t digits = 0;
  bool point = false;
  while (i < text.size() && (is_ascii_digit(text[i]) || (text[i] == '.' && !point))) {
    if (text[i] == '.') {
      point = true;
    } else {
      ++digits;
    }
    mantissa.push_back(text[i++]);
  }
  if (digits == 0)
    return {};
  bool has_exponent = false;
  long exponent = 0;
  if (i < text.size()) {
    const char letter = ascii_upper(text[i]);
    if (letter == 'E' || letter == 'D' || letter == 'Q') {
      ++i;
    } else if (text[i] != '+' && text[i] != '-') {
      return {};
    }
    bool negative = false;
    if (i < text.size() && (text[i] == '+' || text[i] == '-'))
      negative = text[i++] == '-';
    std::size_t exponent_digits = 0;
    while (i < text.size() && is_ascii_digit(text[i])) {
      if (exponent < 100000)
        exponent = exponent * 10 + (text[i] - '0');
      ++i;
      ++exponent_digits;
    }
    if (exponent_digits == 0 || i != text.size())
      return {};
    has_exponent = true;
    if (negative)
      exponent = -exponent;
  }
  // Without a point the last d digits are the fraction (Fortran 13.7.2.3.2).
  long decimal_shift = 0;
  if (!point)
    decimal_shift -= format.decimals;
  const bool scaled = !has_exponent && format.scale != 0;
  if (scaled)
    decimal_shift -= format.scale;
  const long total_exponent = exponent + decimal_shift;
  const std::string number = mantissa + "e" + std::to_string(total_exponent);
  const auto value = convert_decimal(number);
  if (!value)
    return {FieldStatus::kOverflow, 0.0, false};
  return {FieldStatus::kValue, *value, scaled};
}

void read_formatted_values(LineReader& reader, const FortranFormat& format, Index count,
                           Index group, const std::function<std::string(Index)>& element,
                           const std::function<void(Index, double)>& store,
                           Diagnostics* diagnostics) {
  const std::size_t used = format.record_width();
  const std::size_t per_record = format.fields.size();
  Index k = 0;
  std::string padded;
  std::vector<Token> tokens;
  while (k < count) {
    if (!reader.next_line()) {
      reader.fail_at_end(
          fmt::format("the file ends before {} is read ({} of {} values)", element(k), k, count));
    }
    const std::string_view record = reader.line();
    if (record.size() > used && record.substr(used).find_first_not_of(" \t") != std::string::npos) {
      reader.fail(static_cast<long>(used + 1),
                  fmt::format("text beyond the {} fields ({} characters) the format {} declares",
                              per_record, used, format.text));
    }
    for (std::size_t f = 0; f < per_record && k < count; ++f) {
      const FortranField& descriptor = format.fields[f];
      const auto start = static_cast<std::size_t>(descriptor.start);
      const auto width = static_cast<std::size_t>(descriptor.width);
      // A short record is padded with blanks, as Fortran does; only this field is copied.
      if (start + width > record.size() && reader.ends_inside_line())
        fail_cut_record(reader, descriptor, format.text, record, start, element(k));
      padded.assign(start < record.size() ? record.substr(start, width) : std::string_view());
      padded.resize(width, ' ');
      const std::string_view field = padded;
      const long column = static_cast<long>(start + 1);
      const long last_column = static_cast<long>(start + width);
      const FieldValue value = read_fortran_field(field, descriptor);
      switch (value.status) {
        case FieldStatus::kValue:
          if (value.scaled) {
            warn(diagnostics, reader.at(column),
                 fmt::format("{}: field '{}' has no exponent, so the scale factor {}P divides it "
                             "by 10^{}",
                             element(k), field, descriptor.scale, descriptor.scale));
          }
          store(k, value.value);
          break;
        case FieldStatus::kNonFinite:
          reader.fail(column, non_finite_message(element(k), trim_blanks(field), value.value));
        case FieldStatus::kBlank:
          warn(diagnostics, reader.at(column),
               fmt::format("{}: blank field (columns {}-{}) read as 0", element(k), column,
                           last_column));
          store(k, 0.0);
          break;
        case FieldStatus::kOverflow:
          reader.fail(column, fmt::format("{}: field '{}' (columns {}-{}) is a Fortran overflow "
                                          "marker or out of range; the value did not fit its "
                                          "field when it was written",
                                          element(k), field, column, last_column));
        case FieldStatus::kInvalid: {
          reader.split(tokens);
          const std::string hint =
              tokens.size() == per_record
                  ? fmt::format(
                        "; the record holds {} blank-separated numbers, so the declared "
                        "format {} probably does not match the layout",
                        tokens.size(), format.text)
                  : std::string();
          reader.fail(
              column,
              fmt::format("{}: field '{}' (columns {}-{}) is not a number for {}{}{}", element(k),
                          field, column, last_column, descriptor.kind, descriptor.width, hint));
        }
      }
      ++k;
      // A group (row or column) that ends inside the record: when the rest of the record is
      // blank, the writer began the next group on a new record (see the header).
      if (group > 0 && k % group == 0 && f + 1 < per_record) {
        const auto next = static_cast<std::size_t>(format.fields[f + 1].start);
        if (next >= record.size() ||
            record.substr(next).find_first_not_of(" \t") == std::string_view::npos)
          break;
      }
    }
  }
}

}  // namespace rtmor
