#include "support/temporary_names.hpp"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "support/ascii.hpp"
#include "support/owned_folder.hpp"

namespace rtmor {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kTemporaryTag = ".tmp.";
constexpr std::string_view kBackupTag = ".old.tmp.";

fs::path sibling(const fs::path& output, std::string_view tag) {
  return output.parent_path() /
         ("." + output.filename().string() + std::string(tag) + std::to_string(::getpid()));
}

// The PID in `name` when it is exactly "." + output + tag + digits.
std::optional<pid_t> pid_of_leftover(std::string_view name, std::string_view output,
                                     std::string_view tag) {
  const std::size_t prefix = 1 + output.size() + tag.size();
  if (name.size() <= prefix || name[0] != '.' || name.substr(1, output.size()) != output ||
      name.substr(1 + output.size(), tag.size()) != tag)
    return std::nullopt;
  return parse_pid(name.substr(prefix));
}

}  // namespace

std::optional<pid_t> parse_pid(std::string_view digits) {
  if (digits.empty() || digits.size() > 9)
    return std::nullopt;
  pid_t pid = 0;
  for (const char c : digits) {
    if (!is_ascii_digit(c))
      return std::nullopt;
    pid = pid * 10 + (c - '0');
  }
  if (pid <= 0)
    return std::nullopt;
  return pid;
}

namespace {

// Removes a leftover temporary file or folder; a folder only while all of it is rtmor's.
void remove_leftover(const fs::path& path) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(path, ec);
  if (ec)
    return;
  if (fs::is_directory(status)) {
    if (foreign_entries(path, 1).none())
      fs::remove_all(path, ec);
    return;
  }
  fs::remove(path, ec);
}

}  // namespace

bool left_by_a_dead_run(pid_t pid) {
  if (pid == ::getpid())
    return true;
  return ::kill(pid, 0) != 0 && errno == ESRCH;
}

fs::path temporary_path(const fs::path& output) {
  return sibling(output, kTemporaryTag);
}

fs::path backup_path(const fs::path& output) {
  return sibling(output, kBackupTag);
}

void clean_stale_temporaries(const fs::path& output) {
  const fs::path folder = output.parent_path().empty() ? fs::path(".") : output.parent_path();
  const std::string name = output.filename().string();
  // Listed first and handled after, so that the listing never sees its own changes.
  std::vector<fs::path> temporaries, backups;
  std::error_code ec;
  fs::directory_iterator it(folder, ec);
  for (const fs::directory_iterator end; !ec && it != end; it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    if (const auto pid = pid_of_leftover(entry, name, kTemporaryTag); pid)
      temporaries.push_back(it->path());
    else if (const auto backup_pid = pid_of_leftover(entry, name, kBackupTag); backup_pid)
      backups.push_back(it->path());
  }
  const auto dead = [&](const fs::path& path, std::string_view tag) {
    return left_by_a_dead_run(*pid_of_leftover(path.filename().string(), name, tag));
  };
  for (const fs::path& path : temporaries) {
    if (dead(path, kTemporaryTag))
      remove_leftover(path);
  }
  for (const fs::path& path : backups) {
    if (!dead(path, kBackupTag))
      continue;
    struct stat st {};
    if (::lstat(output.c_str(), &st) != 0 && errno == ENOENT)
      ::rename(path.c_str(), output.c_str());
    else
      remove_leftover(path);
  }
}

}  // namespace rtmor
