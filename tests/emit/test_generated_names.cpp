// Names never break the generated code (issue 17): text of the user's in comments and string
// literals of generated code.
#include <doctest/doctest.h>

#include "emit/comment_text.hpp"
#include "emit/number_format.hpp"

using namespace rtmor;

TEST_CASE(
    "generated names: comment text and string literals hold no trigraph, no line break and "
    "no splicing backslash") {
  CHECK(comment_text("plain text, UTF-8 F\xc3\xbc\xc3\x9f"
                     "e") ==
        "plain text, UTF-8 F\xc3\xbc\xc3\x9f"
        "e");
  CHECK(comment_text("a?\?/") == "a?\\077/");
  CHECK(comment_text("?\?\?=") == "?\\077\\077=");
  CHECK(comment_text("dir\\") == "dir\\134");
  CHECK(comment_text("two\nlines\r") == "two lines ");
  CHECK(comment_text("tab\tbell\a") == "tab\tbell\\007");
  CHECK(comment_text("bad \xff byte") == "bad \\377 byte");
  CHECK(comment_text("cut \xe2\x82") == "cut \\342\\202");
  CHECK(string_literal("?\?/") == "\"?\\?/\"");
  CHECK(string_literal("a?b?\?") == "\"a?b?\\?\"");
  CHECK(string_literal("q\"\\") == "\"q\\\"\\\\\"");
}
