#include "support/scratch_folder.hpp"

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <optional>
#include <string_view>
#include <system_error>
#include <vector>

#include "support/errors.hpp"
#include "support/posix_write.hpp"
#include "support/temporary_names.hpp"

namespace rtmor {
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kRandomPart = 6;  // mkdtemp's XXXXXX

// The PID in "rtmor-PURPOSE-PID-XXXXXX", when `name` is such a name.
std::optional<pid_t> pid_of_scratch(std::string_view name, std::string_view prefix) {
  if (name.size() <= prefix.size() + 1 + kRandomPart || name.substr(0, prefix.size()) != prefix ||
      name[name.size() - 1 - kRandomPart] != '-')
    return std::nullopt;
  return parse_pid(name.substr(prefix.size(), name.size() - prefix.size() - 1 - kRandomPart));
}

// True for a folder of this user's that holds only regular files (what a scratch folder holds).
bool looks_like_scratch(const fs::path& folder) {
  struct stat st {};
  if (::lstat(folder.c_str(), &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != ::geteuid())
    return false;
  std::error_code ec;
  fs::directory_iterator it(folder, ec);
  for (const fs::directory_iterator end; !ec && it != end; it.increment(ec)) {
    if (!it->is_regular_file(ec) || it->is_symlink(ec))
      return false;
  }
  return !ec;
}

void remove_stale_scratch_folders(const fs::path& parent, const std::string& prefix) {
  std::vector<fs::path> stale;
  std::error_code ec;
  fs::directory_iterator it(parent, ec);
  for (const fs::directory_iterator end; !ec && it != end; it.increment(ec)) {
    const auto pid = pid_of_scratch(it->path().filename().string(), prefix);
    if (pid && left_by_a_dead_run(*pid))
      stale.push_back(it->path());
  }
  for (const fs::path& folder : stale) {
    if (looks_like_scratch(folder))
      fs::remove_all(folder, ec);
  }
}

}  // namespace

ScratchFolder::ScratchFolder(const std::string& purpose) {
  std::error_code ec;
  fs::path parent = fs::temp_directory_path(ec);
  if (ec)
    parent = "/tmp";
  const std::string prefix = "rtmor-" + purpose + "-";
  remove_stale_scratch_folders(parent, prefix);
  std::string name =
      (parent / (prefix + std::to_string(::getpid()) + "-" + std::string(kRandomPart, 'X')))
          .string();
  // A signal between mkdtemp and the arming leaves an empty folder, which the next run removes.
  if (::mkdtemp(name.data()) == nullptr) {
    const int error = errno;
    throw InputError({parent.string()}, "cannot create a scratch folder: " + describe_errno(error));
  }
  path_ = name;
  try {
    remove_on_signal_ = CleanupOnSignal(OnSignal::remove_folder, path_);
  } catch (...) {
    ::rmdir(path_.c_str());
    throw;
  }
}

ScratchFolder::~ScratchFolder() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
  remove_on_signal_.disarm();
}

void ScratchFolder::write(const std::string& name, std::string_view bytes) const {
  NewFile how;
  how.sync = false;
  write_new_file(path_ / name, bytes, how, path_ / name);
}

}  // namespace rtmor
