// Reading input files whole.
//
// Writing outputs is support/output_files.hpp (included here so that code which includes this
// header for write_file_atomically keeps building).
#pragma once

#include <filesystem>
#include <string>

#include "support/output_files.hpp"

namespace rtmor {

// The bytes of a file; throws InputError naming the file when it cannot be read.
std::string read_file_bytes(const std::filesystem::path& path);

}  // namespace rtmor
