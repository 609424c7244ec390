#include "support/posix_write.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "support/ascii.hpp"
#include "support/errors.hpp"

namespace rtmor {

std::string describe_errno(int error) {
  switch (error) {
    case ENOSPC:
      return "no space left on device";
    case EDQUOT:
      return "disk quota exceeded";
    case EFBIG:
      return "file too large for the file system or for this process's file-size limit";
    default:
      break;
  }
  std::string text = std::generic_category().message(error);
  if (!text.empty())
    text[0] = ascii_lower(text[0]);
  return text;
}

namespace {

// Closes `fd` and removes the partial file, then throws the error of the call that failed.
[[noreturn]] void abandon(int fd, const std::filesystem::path& path, int error,
                          const std::filesystem::path& shown) {
  ::close(fd);
  ::unlink(path.c_str());
  throw InputError({shown.string()}, "cannot write the file: " + describe_errno(error));
}

}  // namespace

void write_new_file(const std::filesystem::path& path, std::string_view bytes, const NewFile& how,
                    const std::filesystem::path& shown) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC,
                        static_cast<mode_t>(how.mode));
  if (fd < 0) {
    const int error = errno;
    throw InputError({shown.string()}, "cannot create the file: " + describe_errno(error));
  }
  if (how.preserve_mode && ::fchmod(fd, how.mode) != 0)
    abandon(fd, path, errno, shown);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR)
        continue;
      abandon(fd, path, errno, shown);
    }
    done += static_cast<std::size_t>(n);
  }
  if (how.sync && ::fsync(fd) != 0)
    abandon(fd, path, errno, shown);
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(path.c_str());
    throw InputError({shown.string()}, "cannot write the file: " + describe_errno(error));
  }
}

void sync_folder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0)
    return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace rtmor
