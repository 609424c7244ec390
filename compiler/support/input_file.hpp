// Reading an input file (a model, a spec, a rig file, a recorded signal): regular files only.
//
// Everything rtmor reads is read whole, so the input must be a regular file, also when it is
// reached through a symbolic link. A FIFO would block the read until some other process writes
// (forever, in a CI job), a device such as /dev/zero or /dev/urandom never ends (the read grows
// until memory runs out), a socket cannot be opened at all. These are refused with an InputError
// (exit 2) that says what the path is, before a byte is read. The check is made on the opened
// file (open with O_NONBLOCK, so that opening a FIFO cannot block, then fstat), so a file swapped
// between a check and the read cannot slip through.
#pragma once

#include <filesystem>
#include <string>

namespace rtmor {

// The bytes of the regular file `path`. Throws InputError naming `path` when it does not exist,
// cannot be opened, is not a regular file (a folder, FIFO, device or socket, also behind a
// symbolic link: the message names the link's target), is a symbolic link that loops or points
// nowhere, or when reading fails.
std::string read_input_file(const std::filesystem::path& path);

// True when there is a directory entry at `path`, whatever it is or leads to: a symbolic link
// that loops or points nowhere counts, so that a reader that looks for optional files reads it
// (and reports the link) instead of taking the file for absent.
bool entry_exists(const std::filesystem::path& path);

}  // namespace rtmor
