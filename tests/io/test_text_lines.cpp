// The byte and line layer (docs/formats.md, "The byte and line layer").
#include <doctest/doctest.h>

#include <string>

#include "io/expect_input_error.hpp"
#include "io/text_lines.hpp"

using namespace rtmor;

TEST_CASE("lines end at LF, CRLF and lone CR, the last line needs no line end") {
  const std::string text = "a\nb\r\nc\rd";
  LineReader reader(text, "t");
  std::vector<std::string> lines;
  std::vector<long> numbers;
  while (reader.next_line()) {
    lines.emplace_back(reader.line());
    numbers.push_back(reader.line_number());
  }
  CHECK(lines == std::vector<std::string>{"a", "b", "c", "d"});
  CHECK(numbers == std::vector<long>{1, 2, 3, 4});
  CHECK(location_of(text, 7, "t").line == 4);  // 'd'
  CHECK(location_of(text, 7, "t").column == 1);
  CHECK(location_of(text, 3, "t").line == 2);  // the '\r' of CRLF still belongs to line 2
}

TEST_CASE("tokens: blanks, tabs and optional separators, with 1-based columns") {
  const std::string text = " 1\t2,3 ,  4  \n";
  LineReader reader(text, "t");
  std::vector<Token> tokens;
  REQUIRE(reader.next_data_line(tokens, '%', ","));
  REQUIRE(tokens.size() == 4);
  CHECK(tokens[0].text == "1");
  CHECK(tokens[0].column == 2);
  CHECK(tokens[2].text == "3");
  CHECK(tokens[2].column == 6);
  CHECK(tokens[3].column == 11);
}

TEST_CASE("bytes: BOM skipped, trailing 0x1A dropped with a warning, binary refused") {
  Diagnostics diagnostics;
  const std::string bom =
      "\xEF\xBB\xBF"
      "1 2\n";
  CHECK(prepare_text(bom, "t", &diagnostics) == "1 2\n");
  CHECK(diagnostics.empty());
  const std::string dos = "1 2\r\n3 4\r\n\x1A";
  CHECK(prepare_text(dos, "t", &diagnostics) == "1 2\r\n3 4\r\n");
  REQUIRE(diagnostics.size() == 1);
  CHECK(diagnostics[0].where.line == 3);
  CHECK(diagnostics[0].message.find("0x1A") != std::string::npos);

  const std::string mat5 = std::string("MATLAB 5.0 MAT-file, Platform: GLNXA64") + '\0' + "xx";
  test::expect_input_error([&] { prepare_text(mat5, "m.mat", nullptr); }, "m.mat",
                           {1, 1, "binary MATLAB MAT-file"});
  const std::string binary = std::string("abc\ndef") + '\0';
  test::expect_input_error([&] { prepare_text(binary, "b", nullptr); }, "b",
                           {2, 4, "binary content"});
  const std::string early_eof =
      "1 2\n\x1A"
      "3 4\n";
  test::expect_input_error([&] { prepare_text(early_eof, "e", nullptr); }, "e",
                           {2, 1, "0x1A before the end"});
}
