#include "support/output_target.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>
#include <vector>

#include "support/errors.hpp"
#include "support/owned_folder.hpp"
#include "support/posix_write.hpp"

namespace rtmor {
namespace fs = std::filesystem;

namespace {

PathKind kind_of(mode_t mode) {
  if (S_ISREG(mode))
    return PathKind::regular_file;
  if (S_ISDIR(mode))
    return PathKind::folder;
  if (S_ISCHR(mode))
    return PathKind::character_device;
  if (S_ISBLK(mode))
    return PathKind::block_device;
  if (S_ISFIFO(mode))
    return PathKind::fifo;
  if (S_ISSOCK(mode))
    return PathKind::socket;
  return PathKind::other;
}

// The first part of `path` (from the root down) that exists and is not a folder; empty when
// there is none.
fs::path first_non_folder(const fs::path& path) {
  fs::path prefix;
  for (const fs::path& part : path) {
    prefix /= part;
    struct stat st {};
    if (::stat(prefix.c_str(), &st) != 0)
      return {};
    if (!S_ISDIR(st.st_mode))
      return prefix;
  }
  return {};
}

// The InputError for a path that lstat/stat could not look at.
[[noreturn]] void throw_uninspectable(const fs::path& requested, int error) {
  if (error == ENOTDIR) {
    if (const fs::path blocker = first_non_folder(requested.parent_path()); !blocker.empty())
      throw InputError({requested.string()},
                       "cannot be written: " + blocker.string() + " is not a folder");
  }
  throw InputError({requested.string()}, "cannot be written: " + describe_errno(error));
}

// What `requested` names, following a final symlink. `path` is where a write must go.
OutputTarget inspect(const fs::path& requested, std::string& via_link) {
  OutputTarget target{requested};
  struct stat st {};
  if (::lstat(requested.c_str(), &st) != 0) {
    const int error = errno;
    if (error != ENOENT)
      throw_uninspectable(requested, error);
    return target;  // absent
  }
  if (S_ISLNK(st.st_mode)) {
    std::error_code ec;
    const fs::path link_text = fs::read_symlink(requested, ec);
    via_link = "is a symbolic link to " + link_text.string() + ", which ";
    if (::stat(requested.c_str(), &st) != 0) {
      const int error = errno;
      if (error == ENOENT)
        throw InputError({requested.string()},
                         via_link +
                             "does not exist; rtmor does not write through a dangling "
                             "link (name the file itself)");
      if (error == ELOOP)
        throw InputError({requested.string()}, "is a loop of symbolic links");
      throw_uninspectable(requested, error);
    }
    target.path = fs::canonical(requested, ec);
    if (ec)
      throw_uninspectable(requested, ec.value());
  }
  target.kind = kind_of(st.st_mode);
  target.mode = st.st_mode & 07777;
  target.owner = st.st_uid;
  target.group = st.st_gid;
  target.device = st.st_dev;
  target.inode = st.st_ino;
  return target;
}

std::string is_what(const std::string& via_link, PathKind kind) {
  return (via_link.empty() ? "is " : via_link + "is ") + describe(kind);
}

}  // namespace

std::string describe(PathKind kind) {
  switch (kind) {
    case PathKind::absent:
      return "absent";
    case PathKind::regular_file:
      return "a regular file";
    case PathKind::folder:
      return "a folder";
    case PathKind::character_device:
      return "a character device";
    case PathKind::block_device:
      return "a block device";
    case PathKind::fifo:
      return "a FIFO (named pipe)";
    case PathKind::socket:
      return "a socket";
    case PathKind::other:
      break;
  }
  return "a special file";
}

OutputTarget file_output_target(const fs::path& requested) {
  if (!requested.has_filename())
    throw InputError({requested.string()}, "expected a file name to write to, not a folder");
  std::string via_link;
  const OutputTarget target = inspect(requested, via_link);
  switch (target.kind) {
    case PathKind::absent:
    case PathKind::regular_file:
      return target;
    case PathKind::folder:
      throw InputError({requested.string()},
                       is_what(via_link, target.kind) + "; expected a file name to write to");
    default:
      throw InputError({requested.string()},
                       is_what(via_link, target.kind) +
                           ", not a regular file; rtmor writes only regular files and never "
                           "replaces a device, FIFO or socket");
  }
}

OutputTarget folder_output_target(const fs::path& requested) {
  const fs::path folder = requested.has_filename() ? requested : requested.parent_path();
  const std::string name = folder.filename().string();
  if (folder.empty() || name.empty() || name == "." || name == "..")
    throw InputError({requested.string()},
                     "names the current folder, a parent of it or the root; rtmor replaces an "
                     "output folder through its parent, so name the folder itself");
  std::string via_link;
  OutputTarget target = inspect(folder, via_link);
  if (target.kind == PathKind::absent)
    return target;
  if (target.kind != PathKind::folder)
    throw InputError({requested.string()},
                     is_what(via_link, target.kind) + "; expected a folder to write the model to");
  if (target.path.filename().empty() || target.path == target.path.root_path())
    throw InputError({requested.string()}, "resolves to the root folder; name another folder");
  constexpr std::size_t kShown = 4;
  const ForeignEntries foreign = foreign_entries(target.path, kShown + 1);
  if (!foreign.unlisted.empty())
    throw InputError(
        {requested.string()},
        "cannot list the folder to check that rtmor may replace it: " + foreign.unlisted);
  if (!foreign.names.empty()) {
    std::string names;
    for (std::size_t i = 0; i < foreign.names.size() && i < kShown; ++i)
      names += (names.empty() ? "'" : ", '") + foreign.names[i] + "'";
    throw InputError({requested.string()},
                     "the folder holds files that rtmor did not write (" + names +
                         (foreign.names.size() > kShown ? ", ..." : "") +
                         "), so rtmor will not replace it; name a new or empty folder, or "
                         "one rtmor wrote (it holds a " +
                         kOutputMarker + " file or only model files)");
  }
  return target;
}

void create_output_folder(const fs::path& folder, const fs::path& output) {
  if (folder.empty())
    return;
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (!ec)
    return;
  if (const fs::path blocker = first_non_folder(folder); !blocker.empty())
    throw InputError({output.string()}, "cannot create the folder " + folder.string() + ": " +
                                            blocker.string() + " is not a folder");
  throw InputError({output.string()}, "cannot create the folder " + folder.string() + ": " +
                                          describe_errno(ec.value()));
}

}  // namespace rtmor
