#include "support/file_io.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

#include "support/errors.hpp"

namespace rtmor {
namespace fs = std::filesystem;

std::string read_file_bytes(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw InputError({path.string()}, "expected a file but found a folder");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError({path.string()}, "cannot open the file for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad())
    throw InputError({path.string()}, "reading the file failed");
  return std::move(buffer).str();
}

}  // namespace rtmor
