// Checks that a reader refuses its input with an InputError at an exact place and with a message
// that says what is wrong.
#pragma once

#include <doctest/doctest.h>

#include <string>

#include "support/errors.hpp"

namespace rtmor::test {

struct ExpectedError {
  long line = 0;
  long column = 0;  // 0: not checked
  std::string message_part;
};

template <typename Read>
void expect_input_error(Read read, const std::string& file, const ExpectedError& expected) {
  bool thrown = false;
  try {
    read();
  } catch (const InputError& e) {
    thrown = true;
    INFO("message: " << e.what());
    CHECK(e.where().file == file);
    CHECK(e.where().line == expected.line);
    if (expected.column != 0)
      CHECK(e.where().column == expected.column);
    CHECK(e.message().find(expected.message_part) != std::string::npos);
  }
  CHECK_MESSAGE(thrown, "expected an InputError containing '" << expected.message_part << "'");
}

}  // namespace rtmor::test
