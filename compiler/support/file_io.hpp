// Reading input files whole, and writing outputs atomically.
//
// Outputs are never left half-written: a file is written to a temporary sibling and renamed over
// the target, and a folder of files is assembled in a temporary sibling folder and renamed into
// place, so a failure at any point leaves the previous output (or nothing) behind.
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace rtmor {

// The bytes of a file; throws InputError naming the file when it cannot be read.
std::string read_file_bytes(const std::filesystem::path& path);

// Writes `bytes` to `path` through a temporary file and a rename.
void write_file_atomically(const std::filesystem::path& path, const std::string& bytes);

// Makes `dir` a folder holding exactly the files {name -> bytes}, replacing what it held before
// (so no stale file of an earlier output survives), through a temporary sibling folder; the
// folder appears complete or not at all.
void write_folder_atomically(const std::filesystem::path& dir,
                             const std::map<std::string, std::string>& files);

}  // namespace rtmor
