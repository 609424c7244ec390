#include "support/input_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <optional>

#include "support/errors.hpp"

namespace rtmor {
namespace fs = std::filesystem;

namespace {

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode))
    return "a folder";
  if (S_ISFIFO(mode))
    return "a FIFO (named pipe)";
  if (S_ISCHR(mode))
    return "a character device";
  if (S_ISBLK(mode))
    return "a block device";
  if (S_ISSOCK(mode))
    return "a socket";
  return "a special file";
}

bool is_link(const fs::path& path) {
  struct stat link {};
  return ::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode);
}

// Where a symbolic link leads in the end, for messages: its fully resolved target when there is
// one, else what the link itself holds.
std::string link_target(const fs::path& path) {
  std::error_code ec;
  const fs::path resolved = fs::canonical(path, ec);
  if (!ec)
    return resolved.string();
  const fs::path target = fs::read_symlink(path, ec);
  return ec ? std::string("?") : target.string();
}

// "a FIFO (named pipe)", or through a link "a symbolic link to '/tmp/f', a FIFO (named pipe)".
std::string described(const fs::path& path, mode_t mode) {
  if (is_link(path))
    return fmt::format("a symbolic link to '{}', {}", link_target(path), kind_of(mode));
  return kind_of(mode);
}

// Why open(2) failed on an existing path, when the reason is the path's kind rather than an
// access problem: a link that loops or dangles.
std::optional<std::string> link_problem(const fs::path& path, int error) {
  if (error == ELOOP)
    return "a symbolic link that loops (it leads back to itself, directly or through other "
           "links), so it cannot be resolved";
  if (error == ENOENT && is_link(path)) {
    std::error_code ec;
    const fs::path target = fs::read_symlink(path, ec);
    return fmt::format("a symbolic link to '{}', which does not exist",
                       ec ? std::string("?") : target.string());
  }
  return std::nullopt;
}

[[noreturn]] void refuse_kind(const fs::path& path, const std::string& kind) {
  if (kind == "a folder")
    throw InputError({path.string()}, "expected a file but found a folder");
  throw InputError({path.string()},
                   fmt::format("this is {}; expected a regular file (inputs are read whole: a "
                               "FIFO would block until another program writes to it, a device "
                               "such as /dev/zero never ends)",
                               kind));
}

// Closes the descriptor on every path out of read_input_file.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0)
      ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

bool entry_exists(const fs::path& path) {
  struct stat link {};
  return ::lstat(path.c_str(), &link) == 0;
}

std::string read_input_file(const fs::path& path) {
  // O_NONBLOCK: opening a FIFO for reading must not wait for a writer; O_NOCTTY: a terminal
  // device never becomes the controlling terminal.
  const FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  if (fd.get() < 0) {
    const int error = errno;
    if (const auto problem = link_problem(path, error))
      refuse_kind(path, *problem);
    if (error == ENXIO) {  // a socket (or a device without its driver) cannot be opened
      struct stat st {};
      if (::stat(path.c_str(), &st) == 0)
        refuse_kind(path, described(path, st.st_mode));
    }
    if (error == ENOENT)
      throw InputError({path.string()}, "no such file");
    throw InputError({path.string()},
                     fmt::format("cannot open the file for reading: {}", std::strerror(error)));
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) {
    throw InputError({path.string()},
                     fmt::format("cannot read the file: {}", std::strerror(errno)));
  }
  if (!S_ISREG(st.st_mode))
    refuse_kind(path, described(path, st.st_mode));
  // A regular file: back to blocking reads (O_NONBLOCK has no effect on regular files, but a
  // descriptor in the usual state is easier to reason about).
  const int flags = ::fcntl(fd.get(), F_GETFL);
  if (flags >= 0)
    ::fcntl(fd.get(), F_SETFL, flags & ~O_NONBLOCK);
  // The size is a hint only (files under /proc claim 0 or terabytes); reading goes to the end.
  // The bytes are read into the string itself (no bounce buffer: a dense model's A.mtx is
  // tens of megabytes), which grows by doubling when the file turns out longer than stated.
  constexpr off_t kLargestReservation = off_t{1} << 30;
  constexpr std::size_t kSmallestGrowth = 65536;
  std::string bytes;
  std::size_t size = 0;
  if (st.st_size > 0 && st.st_size <= kLargestReservation)
    bytes.resize(static_cast<std::size_t>(st.st_size) + 1);  // + 1: the end is seen at once
  while (true) {
    if (size == bytes.size())
      bytes.resize(std::max(2 * bytes.size(), size + kSmallestGrowth));
    const ssize_t got = ::read(fd.get(), bytes.data() + size, bytes.size() - size);
    if (got == 0)
      break;
    if (got < 0) {
      if (errno == EINTR)
        continue;
      throw InputError({path.string()},
                       fmt::format("reading the file failed: {}", std::strerror(errno)));
    }
    size += static_cast<std::size_t>(got);
  }
  bytes.resize(size);
  return bytes;
}

}  // namespace rtmor
