#include "support/file_io.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

#include "support/errors.hpp"
#include "support/input_file.hpp"

namespace rtmor {
namespace fs = std::filesystem;

std::string read_file_bytes(const fs::path& path) {
  return read_input_file(path);
}

}  // namespace rtmor
