// What an output path names, and whether rtmor may write there.
//
// rtmor writes only regular files, and folders of its own (support/owned_folder.hpp). Anything
// else at an output path is refused with an InputError (exit 2) that names the path and says
// what it is, before a byte is written: a device (`--json /dev/null` as root would otherwise
// replace /dev/null with a regular file), a FIFO, a socket, a folder where a file is expected or
// a file where a folder is expected.
//
// Symbolic links are followed, and what they name must be acceptable itself. A link to a regular
// file is kept: the file it names is replaced (atomically, in that file's own folder), as an
// editor saving through a link does. A link to a folder is kept the same way. A dangling link, a
// link loop, or a link to a device, FIFO or socket is refused.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>

namespace rtmor {

enum class PathKind {
  absent,
  regular_file,
  folder,
  character_device,
  block_device,
  fifo,
  socket,
  other,
};

// "a regular file", "a character device", "a FIFO (named pipe)", ...
std::string describe(PathKind kind);

// Where a write goes.
struct OutputTarget {
  std::filesystem::path path;        // the path given, or the canonical path a symlink resolves to
  PathKind kind = PathKind::absent;  // what is at `path` now
  mode_t mode = 0;                   // permission bits of what is there (not when absent)
  uid_t owner = 0;
  gid_t group = 0;
  dev_t device = 0;  // with `inode`: the same file still there when the commit starts?
  ino_t inode = 0;
};

// The target of a file output: `requested` when absent or a regular file, the file a symlink
// names. Throws InputError naming `requested` otherwise (and when the name ends in '/').
OutputTarget file_output_target(const std::filesystem::path& requested);

// The target of a folder output (a trailing '/' is ignored): absent, or a folder that rtmor may
// replace. Refuses '.', '..' and the root (a folder is replaced through its parent, so it must be
// named), any non-folder, and a folder holding files that are not rtmor's (listing them).
OutputTarget folder_output_target(const std::filesystem::path& requested);

// Creates `folder` and its missing parents. Throws InputError naming `output` (the file or
// folder being written) and the part of the path that is not a folder, or the reason.
void create_output_folder(const std::filesystem::path& folder, const std::filesystem::path& output);

}  // namespace rtmor
