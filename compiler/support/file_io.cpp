#include "support/file_io.hpp"

#include <unistd.h>

#include <fstream>
#include <sstream>
#include <system_error>

#include "support/errors.hpp"
#include "support/input_file.hpp"

namespace rtmor {
namespace fs = std::filesystem;

namespace {

// A sibling name unique to this process, so concurrent runs never share a temporary.
fs::path temporary_sibling(const fs::path& target) {
  return target.parent_path() /
         ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()));
}

void write_plain(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out)
    throw InputError({path.string()}, "cannot open the file for writing");
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out)
    throw InputError({path.string()}, "writing the file failed");
}

}  // namespace

std::string read_file_bytes(const fs::path& path) {
  return read_input_file(path);
}

void write_file_atomically(const fs::path& path, const std::string& bytes) {
  const fs::path parent = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  const fs::path temp = temporary_sibling(parent / path.filename());
  try {
    write_plain(temp, bytes);
    fs::rename(temp, parent / path.filename());
  } catch (...) {
    fs::remove(temp, ec);
    throw;
  }
}

void write_folder_atomically(const fs::path& dir, const std::map<std::string, std::string>& files) {
  const fs::path target = dir.has_filename() ? dir : dir.parent_path();
  const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (fs::exists(target, ec) && !fs::is_directory(target, ec)) {
    throw InputError({target.string()}, "the output exists and is not a folder");
  }
  const fs::path temp = temporary_sibling(parent / target.filename());
  try {
    fs::remove_all(temp, ec);
    fs::create_directories(temp);
    for (const auto& [name, bytes] : files)
      write_plain(temp / name, bytes);
    const fs::path old = temporary_sibling(parent / (target.filename().string() + ".old"));
    const bool had_old = fs::exists(target, ec);
    if (had_old)
      fs::rename(target, old);
    fs::rename(temp, target);
    if (had_old)
      fs::remove_all(old, ec);
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(temp, ec);
    throw InputError({target.string()}, std::string("cannot write the output folder: ") + e.what());
  } catch (...) {
    fs::remove_all(temp, ec);
    throw;
  }
}

}  // namespace rtmor
