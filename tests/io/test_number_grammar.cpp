// The free-format number grammar and the Fortran fields (docs/formats.md, "The number grammar"
// and "Fortran fields").
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "io/expect_input_error.hpp"
#include "io/fortran_format.hpp"
#include "io/number_token.hpp"

using namespace rtmor;

TEST_CASE("free-format numbers: E and D exponents, 1- to 3-digit exponents, short forms") {
  const auto value = [](std::string_view t) {
    const FreeNumber n = parse_free_number(t);
    REQUIRE(n.status == NumberStatus::kFinite);
    return n.value;
  };
  // Each expected value is the same decimal written as a C++ literal (correctly rounded too).
  CHECK(value("1.0D+03") == 1000.0);
  CHECK(value("1.0d-3") == 1.0e-3);
  CHECK(value("7.072906667E+006") == 7.072906667e6);
  CHECK(value("1.00000E+0") == 1.0);
  CHECK(value("5.551115123E-014") == 5.551115123e-14);
  CHECK(value(".5") == 0.5);
  CHECK(value("5.") == 5.0);
  CHECK(value("+0") == 0.0);
  CHECK(value("0.1") == 0.1);
  CHECK(std::signbit(value("-0.0")));
  CHECK(value("1E-310") == 1e-310);  // subnormal, kept
  CHECK(value("1E-310") > 0.0);
}

TEST_CASE("free-format numbers: non-finite spellings are recognized, the rest is refused") {
  for (const char* nan : {"NaN", "nan", "-1.#IND", "1.#QNAN", "-nan(ind)"}) {
    const FreeNumber n = parse_free_number(nan);
    CHECK_MESSAGE(n.status == NumberStatus::kNonFinite, nan);
    CHECK_MESSAGE(std::isnan(n.value), nan);
  }
  for (const char* inf : {"Inf", "+Inf", "Infinity", "1.#INF"}) {
    const FreeNumber n = parse_free_number(inf);
    CHECK_MESSAGE(n.status == NumberStatus::kNonFinite, inf);
    CHECK_MESSAGE(n.value == std::numeric_limits<double>::infinity(), inf);
  }
  CHECK(parse_free_number("-Inf").value == -std::numeric_limits<double>::infinity());
  CHECK(parse_free_number("1e400").status == NumberStatus::kOverflow);
  CHECK(parse_free_number("-1D999").status == NumberStatus::kOverflow);
  for (const char* bad : {"0x1p3", "1,5", "1,000.5", "12abc", "1.5.2", "1e", "1e+", "1-2", "1+100",
                          "", "+", ".", "-.e1", "E5", "1 2", "1.0Q+03", "*****"}) {
    CHECK_MESSAGE(parse_free_number(bad).status == NumberStatus::kInvalid, bad);
  }
}

TEST_CASE("Fortran formats: descriptors, repeat, scale factor, blanks, others unsupported") {
  const SourceLocation at{"f.mat", 2, 9};
  const FortranFormat e = parse_fortran_format("(1P3E25.17)", at);
  REQUIRE(e.fields.size() == 3);
  CHECK(e.fields[0].kind == 'E');
  CHECK(e.fields[0].width == 25);
  CHECK(e.fields[0].decimals == 17);
  CHECK(e.fields[0].scale == 1);
  CHECK(e.fields[2].start == 50);
  CHECK(e.record_width() == 75);
  const FortranFormat f = parse_fortran_format("( 3F6.3 )", at);
  REQUIRE(f.fields.size() == 3);
  CHECK((f.fields[1].kind == 'F' && f.fields[1].width == 6 && f.fields[1].decimals == 3 &&
         f.fields[1].scale == 0 && f.fields[1].start == 6));
  const FortranFormat i = parse_fortran_format("(6I10)", at);
  CHECK((i.fields.size() == 6 && i.fields[5].kind == 'I' && i.fields[5].width == 10));
  const FortranFormat g = parse_fortran_format("(2P, 4G15.7E3)", at);
  CHECK((g.fields.size() == 4 && g.fields[0].kind == 'G' && g.fields[3].width == 15 &&
         g.fields[3].scale == 2));
  CHECK(parse_fortran_format("(D24.16)", at).fields.size() == 1);
  for (const char* bad :
       {"(3A8)", "(3E25)", "3E25.17", "()", "(P3E25.17)", "(0E10.3)", "(3X,E10.3)", "(3E2000.3)",
        "(3E25.17,)", "(I8,,E22.14)", "(2(I8,E22.14))", "(1P)", "(I8 E22.14)", "(3)"}) {
    test::expect_input_error([&] { parse_fortran_format(bad, at); }, "f.mat",
                             {2, 9,
                              "unsupported "
                              "format"});
  }
}

TEST_CASE("Fortran formats: lists mixing integer and real descriptors, as ADAMSMAT2 writes them") {
  const SourceLocation at{"f.mtx", 5, 45};
  // ( 1I8, 3E22.14 ): a node label, then its three coordinates.
  const FortranFormat selnod = parse_fortran_format("( 1I8, 3E22.14 )", at);
  REQUIRE(selnod.fields.size() == 4);
  CHECK(
      (selnod.fields[0].kind == 'I' && selnod.fields[0].width == 8 && selnod.fields[0].start == 0));
  for (std::size_t k = 1; k < 4; ++k) {
    CHECK(selnod.fields[k].kind == 'E');
    CHECK(selnod.fields[k].width == 22);
    CHECK(selnod.fields[k].decimals == 14);
    CHECK(selnod.fields[k].start == static_cast<int>(8 + 22 * (k - 1)));
  }
  CHECK(selnod.record_width() == 74);
  // The repeat count omitted (`E22.14` is one field).
  const FortranFormat sparse = parse_fortran_format("( 2I8, E22.14 )", at);
  REQUIRE(sparse.fields.size() == 3);
  CHECK((sparse.fields[1].kind == 'I' && sparse.fields[2].kind == 'E' &&
         sparse.fields[2].start == 16));
  // A scale factor applies to the real descriptors after it, not to integers or those before.
  const FortranFormat scaled = parse_fortran_format("(F8.3, 1P, I5, 2E15.6)", at);
  REQUIRE(scaled.fields.size() == 4);
  CHECK(scaled.fields[0].scale == 0);
  CHECK(scaled.fields[1].scale == 0);
  CHECK(scaled.fields[2].scale == 1);
  CHECK(scaled.fields[3].start == 28);
  test::expect_input_error([&] { parse_fortran_format("(50000I2, 50001E3.1)", at); }, "f.mtx",
                           {5, 45, "more than 100000 fields per record in all"});
  test::expect_input_error([&] { parse_fortran_format("( 1I8 3E22.14 )", at); }, "f.mtx",
                           {5, 45, "expected ',' or ')' after the descriptor 1I83, found 'E'"});
}

TEST_CASE("Fortran formats: a count above its limit is named as such, not as missing") {
  const SourceLocation at{"f.mat", 2, 24};
  // Before: "the field width is missing" (the digits overflowed the reader's counter).
  test::expect_input_error(
      [&] { parse_fortran_format("(1P3E99999999.17)", at); }, "f.mat",
      {2, 24, "the field width 99999999 is above the limit of 1000 characters"});
  test::expect_input_error([&] { parse_fortran_format("(3E99999999999999999999.1)", at); }, "f.mat",
                           {2, 24,
                            "the field width more than 999999999 is above the "
                            "limit of 1000 characters"});
  test::expect_input_error([&] { parse_fortran_format("(1P3E25.5000)", at); }, "f.mat",
                           {2, 24, "the number of decimals 5000 is above the limit of 1000"});
  test::expect_input_error([&] { parse_fortran_format("(200000E25.17)", at); }, "f.mat",
                           {2, 24, "the repeat count 200000 is above the limit of 100000"});
  test::expect_input_error([&] { parse_fortran_format("(2000P3E25.17)", at); }, "f.mat",
                           {2, 24, "the scale factor 2000P is above the limit of 1000"});
  CHECK(parse_fortran_format("(1000E1000.1000)", at).fields[999].width == 1000);  // the limits
}

TEST_CASE("Fortran fields: blanks, touching signs, missing exponent letter, kP, overflow") {
  const SourceLocation at{"f", 1, 1};
  const FortranFormat e = parse_fortran_format("(3E25.17)", at);
  const auto read = [](std::string_view field, const FortranFormat& format) {
    return read_fortran_field(field, format.fields.front());
  };
  CHECK(read("  1.00000000000000000E+00", e).value == 1.0);
  CHECK(read(" -2.5D-003", e).value == -2.5e-3);
  CHECK(read("0.1234567-100", e).value == 0.1234567e-100);  // exponent letter dropped
  CHECK(read("1.0+100", e).value == 1.0e100);
  CHECK(read(" 1 . 5 E 2", e).value == 150.0);  // blanks inside a field do not count (BN)
  CHECK(read("      ", e).status == FieldStatus::kBlank);
  CHECK(read("******", e).status == FieldStatus::kOverflow);
  CHECK(read("1.0E+999", e).status == FieldStatus::kOverflow);
  CHECK(read("NaN", e).status == FieldStatus::kNonFinite);
  CHECK(read("1.5.2", e).status == FieldStatus::kInvalid);
  CHECK(read("12abc", e).status == FieldStatus::kInvalid);
  const FortranFormat f = parse_fortran_format("(3F8.3)", at);
  CHECK(read("    1234", f).value == 1.234);  // no point: d implied decimals
  CHECK(read("  -1.500", f).value == -1.5);
  const FortranFormat scaled = parse_fortran_format("(1P3E15.6)", at);
  const FieldValue with_exponent = read(" 1.234560E+02", scaled);
  CHECK(with_exponent.value == 123.456);  // an exponent present: kP has no effect
  CHECK_FALSE(with_exponent.scaled);
  const FieldValue without = read("  12.3456", scaled);
  CHECK(without.value == 1.23456);  // no exponent: divided by 10^k
  CHECK(without.scaled);
  const FortranFormat i = parse_fortran_format("(4I5)", at);
  CHECK(read("  -12", i).value == -12.0);
  CHECK(read(" 1.5 ", i).status == FieldStatus::kInvalid);
}
