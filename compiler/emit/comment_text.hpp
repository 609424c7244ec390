// Text of the user's (a file name, a signal name, an option's value) inside a `//` comment of
// generated code, so that the comment stays a comment and the file compiles without warnings.
//
// What could go wrong: a line break would end the comment (the next part would be code); a
// backslash at the end of the line splices the next line into the comment (-Wcomment); a
// trigraph such as ??/ is a backslash where trigraphs are on (C, -trigraphs) and a -Wtrigraphs
// warning where they are off; bytes that are not UTF-8 are rejected by some tools. So line
// breaks become spaces (the notes of the pipeline are sentences separated by them), and the
// other control characters, every backslash, bytes that are not well-formed UTF-8, and every
// '?' that follows a '?' are written as C's three-digit octal escapes (\012, \134, \077): the
// comment then holds no "??" and no backslash that is not the start of an escape, and the text
// can be read back exactly, line breaks aside. Other text, UTF-8 included, is kept as it is.
#pragma once

#include <string>
#include <string_view>

namespace rtmor {

std::string comment_text(std::string_view text);

}  // namespace rtmor
