#include <doctest/doctest.h>

#include "model/identifiers.hpp"

using namespace rtmor;

TEST_CASE("names become C++ identifiers") {
  CHECK(to_identifier("strut_force") == "strut_force");
  CHECK(to_identifier("strut force [N]") == "strut_force_N");
  CHECK(to_identifier("testrig.body_roll_rate") == "testrig_body_roll_rate");
  CHECK(to_identifier("1st mode") == "s_1st_mode");
  CHECK(to_identifier("  ") == "signal");
  CHECK(to_identifier("class") == "class_");
  CHECK(to_identifier("__x__") == "x");
  CHECK(to_identifier("F\xc3\xbc\x62") == "F_b");  // non-ASCII letters are separators
  // No double underscore survives (reserved in C++), also from runs of '_' in the name.
  CHECK(to_identifier("a__b") == "a_b");
  CHECK(to_identifier("a_ _b") == "a_b");
  // Keywords of C and C++, alternative tokens, macros of the standard headers, reserved
  // namespaces: a trailing '_'.
  CHECK(to_identifier("restrict") == "restrict_");
  CHECK(to_identifier("xor") == "xor_");
  CHECK(to_identifier("co_await") == "co_await_");
  CHECK(to_identifier("NULL") == "NULL_");
  CHECK(to_identifier("EOF") == "EOF_");
  CHECK(to_identifier("errno") == "errno_");
  CHECK(to_identifier("assert") == "assert_");
  CHECK(to_identifier("EINVAL") == "EINVAL_");
  CHECK(to_identifier("SIGINT") == "SIGINT_");
  CHECK(to_identifier("UINT_LEAST16_MAX") == "UINT_LEAST16_MAX_");
  CHECK(to_identifier("linux") == "linux_");
  CHECK(to_identifier("std") == "std_");
  // Words that only look close to those stay as they are.
  CHECK(to_identifier("Null") == "Null");
  CHECK(to_identifier("EMotor") == "EMotor");
  CHECK(to_identifier("SIGMA") == "SIGMA");
  CHECK(to_identifier("INTERVAL") == "INTERVAL");
  CHECK(to_identifier("Input") == "Input");  // only the struct's own name is closed (below)
}

TEST_CASE("reserved words say why") {
  CHECK(reserved_word_problem("class") == "'class' is a C++ keyword");
  CHECK(reserved_word_problem("and_eq") == "'and_eq' is a C++ alternative token (a keyword)");
  CHECK(reserved_word_problem("_Bool") == "'_Bool' is a C keyword");
  CHECK(reserved_word_problem("_Model") ==
        "'_Model' is reserved to the implementation (it starts with '_')");
  CHECK(reserved_word_problem("a__b") ==
        "'a__b' is reserved to the implementation (it holds '__')");
  CHECK(reserved_word_problem("NULL") == "'NULL' is a macro of <stddef.h>");
  CHECK(reserved_word_problem("stdin") == "'stdin' is a macro of <stdio.h>");
  CHECK(reserved_word_problem("INT8_C")->find("<stdint.h>") != std::string::npos);
  CHECK(reserved_word_problem("unix") ==
        "'unix' is a macro GCC and clang predefine in the GNU modes");
  CHECK(reserved_word_problem("posix") == "'posix' is a namespace reserved by the C++ standard");
  CHECK_FALSE(reserved_word_problem("Washer1Dof"));
  CHECK_FALSE(reserved_word_problem("strut_force"));
  CHECK(is_c_or_cpp_keyword("typeof"));
  CHECK_FALSE(is_c_or_cpp_keyword("NULL"));
}

TEST_CASE("plain identifiers") {
  for (const char* word : {"a", "Washer1Dof", "strut_force", "x1_y2", "A_B_C"})
    CHECK_MESSAGE(is_plain_identifier(word), word);
  for (const char* word : {"", "_a", "a_", "a__b", "1a", "a-b", "a b", "F\xc3\xbc"})
    CHECK_FALSE_MESSAGE(is_plain_identifier(word), word);
}

TEST_CASE("identifiers are made unique without taking another name's identifier") {
  const auto ids = [](const std::vector<std::string>& names) {
    return to_unique_identifiers(names, "input", "Input").identifiers;
  };
  CHECK(ids({"a.b", "a b", "a_b"}) == std::vector<std::string>{"a_b", "a_b_2", "a_b_3"});
  // "x_2" is a name of its own, so the second "x" must skip it.
  CHECK(ids({"x", "x", "x_2"}) == std::vector<std::string>{"x", "x_3", "x_2"});
  // The C interface upper-cases identifiers: names equal up to case are made unique too.
  CHECK(ids({"force", "FORCE", "Force"}) ==
        std::vector<std::string>{"force", "FORCE_2", "Force_3"});
  // A suffix after a keyword's '_' does not make "__".
  CHECK(ids({"class", "class_"}) == std::vector<std::string>{"class_", "class_2"});
  // A member may not have its struct's name.
  CHECK(ids({"Input", "Output"}) == std::vector<std::string>{"Input_", "Output"});
}

TEST_CASE("identifiers say why they are not the name") {
  const SignalIdentifiers ids = to_unique_identifiers(
      {"force", "FORCE", "Input", "class", "strut force [N]", "force"}, "input", "Input");
  REQUIRE(ids.reasons.size() == 6);
  CHECK(ids.reasons[0].empty());
  CHECK(ids.reasons[1] ==
        "FORCE is the identifier of input 'force' up to case (the C interface upper-cases "
        "identifiers)");
  CHECK(ids.reasons[2] == "'Input' is the name of the struct that holds it");
  CHECK(ids.reasons[3] == "'class' is a C++ keyword");
  CHECK(ids.reasons[4] ==
        "a C identifier holds only ASCII letters, digits and single '_', and starts with a letter");
  CHECK(ids.reasons[5] == "force is the identifier of input 'force'");
  CHECK(ids.identifiers[5] == "force_3");
}

TEST_CASE("signal names must be UTF-8 text without control characters") {
  CHECK_FALSE(signal_name_problem("strut force [N]"));
  CHECK_FALSE(
      signal_name_problem("F\xc3\xbc\xc3\x9f"
                          "e"));                                 // Füße
  CHECK_FALSE(signal_name_problem("\xe6\x97\xa5\xe6\x9c\xac"));  // 日本
  CHECK_FALSE(signal_name_problem("\xf0\x9f\x9a\x97 load"));     // U+1F697, four bytes
  CHECK_FALSE(signal_name_problem("?\?/ and \\ and \"'"));  // only control characters are refused
  CHECK(signal_name_problem("tab\tx")->find("0x09") != std::string::npos);
  CHECK(signal_name_problem("y\nz") == "byte 2 is the control character 0x0a");
  CHECK(signal_name_problem("del\x7f") == "byte 4 is the control character 0x7f");
  CHECK(signal_name_problem("f\xffo") == "byte 2 (0xff) is not part of well-formed UTF-8");
  // The forms RFC 3629 excludes: a stray continuation byte, a truncated sequence, an overlong
  // form, a UTF-16 surrogate, a code point above U+10FFFF.
  CHECK(signal_name_problem("\x80"));
  CHECK(signal_name_problem("a\xe2\x82"));
  CHECK(signal_name_problem("\xc0\xaf"));
  CHECK(signal_name_problem("\xe0\x80\xaf"));
  CHECK(signal_name_problem("\xed\xa0\x80"));
  CHECK(signal_name_problem("\xf4\x90\x80\x80"));
  CHECK(printable_name("f\xffo\n\xc3\xbc") == "f\\xffo\\x0a\xc3\xbc");
}
