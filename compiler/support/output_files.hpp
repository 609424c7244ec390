// Writing rtmor's outputs, safely by construction. Every writer of rtmor uses this module (the
// CLI's outputs, model folders, `rtmor compare`'s JSON and HTML, the rig demo's summary, the
// paper-validation figures).
//
// What it guarantees:
//   - Only regular files, and folders that rtmor wrote, are replaced (support/output_target.hpp,
//     support/owned_folder.hpp); anything else is an InputError (exit 2) naming the path and
//     what it is, and nothing is written.
//   - An output appears whole or not at all: new bytes go to a hidden temporary next to the
//     output (support/temporary_names.hpp), are fsynced (rig PCs lose power), and are renamed
//     into place. Several files are one commit: all are written first, then renamed one by one,
//     and when a rename fails the ones already renamed are put back as they were.
//   - SIGINT, SIGTERM and SIGHUP during a write remove the temporaries and undo a half-done
//     commit (support/signal_cleanup.hpp); what SIGKILL or a power cut leaves is cleaned by the
//     next write to the same output.
//   - A failed write (a full disk: ENOSPC, EDQUOT, EFBIG) names the output the user asked for
//     and the reason ("no space left on device"), never the temporary.
//   - A replaced file keeps its permission bits (and, when rtmor runs as root, its owner).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace rtmor {

// Writes `bytes` to the file `path` (created with its missing parent folders), atomically.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

// One file of a multi-file output.
struct OutputFile {
  std::filesystem::path path;
  std::string_view bytes;
};

// Writes every file, all or nothing: each target is checked before anything is written, every
// temporary is written before the first rename, and a failure puts back what was there.
void write_files_atomically(const std::vector<OutputFile>& files);

// Makes `dir` a folder holding exactly the files {name -> bytes} and the marker
// support/owned_folder.hpp describes, replacing the folder that was there when rtmor may
// (so no stale file of an earlier output survives). The new folder is assembled next to `dir`
// and swapped in with one rename (renameat2 RENAME_EXCHANGE; on a file system without it the old
// folder is moved aside first and put back if the second rename fails).
void write_folder_atomically(const std::filesystem::path& dir,
                             const std::map<std::string, std::string>& files);

// The checks of write_file_atomically / write_folder_atomically alone, nothing written: for a
// program that should refuse a bad output path before a long computation, not after it.
void check_output_file(const std::filesystem::path& path);
void check_output_folder(const std::filesystem::path& dir);

namespace testing {

// The points of a write where the tests' hook is called (with the output the user named).
enum class WriteStage {
  staged,         // every temporary written, nothing renamed yet
  before_rename,  // before each file of a commit is renamed into place (once for a folder)
};
using WriteHook = void (*)(WriteStage stage, const std::filesystem::path& output);

// Sets the hook (nullptr: none). For tests only: a test pauses a write there to send a signal,
// or puts an obstacle in the way of a rename.
void set_write_hook(WriteHook hook);

}  // namespace testing
}  // namespace rtmor
