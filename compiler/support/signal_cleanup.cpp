#include "support/signal_cleanup.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <limits.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>

#include "support/errors.hpp"

namespace rtmor {
namespace {

constexpr int kSlots = 64;

enum SlotState : int { kFree = 0, kFilling = 1, kArmed = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  OnSignal action = OnSignal::remove_file;
  char path[PATH_MAX] = {};
  char restore_to[PATH_MAX] = {};
};

// Static storage: the handler touches nothing that is allocated.
std::array<Slot, kSlots> slots;
static_assert(std::atomic<int>::is_always_lock_free, "the handler reads the states lock-free");

constexpr std::array<int, 3> kCleanedSignals = {SIGINT, SIGTERM, SIGHUP};

// Removes the entries of a flat folder, then the folder. getdents64 through syscall() because
// opendir/readdir allocate and are not async-signal-safe. The listing is read again after each
// batch of unlinks, since removing entries while reading may skip some.
void remove_flat_folder(const char* path) {
  const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd >= 0) {
    alignas(8) static char buffer[8192];
    for (int pass = 0; pass < 1000; ++pass) {
      ::lseek(fd, 0, SEEK_SET);
      const long n = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
      if (n <= 0)
        break;
      bool removed_any = false;
      for (long offset = 0; offset < n;) {
        // struct linux_dirent64: d_ino (8), d_off (8), d_reclen (2), d_type (1), d_name.
        unsigned short reclen = 0;
        std::memcpy(&reclen, buffer + offset + 16, sizeof reclen);
        const char* name = buffer + offset + 19;
        if (std::strcmp(name, ".") != 0 && std::strcmp(name, "..") != 0)
          removed_any = ::unlinkat(fd, name, 0) == 0 || removed_any;
        offset += reclen;
      }
      if (!removed_any)
        break;
    }
    ::close(fd);
  }
  ::rmdir(path);
}

void on_signal(int signal_number) {
  const int saved_errno = errno;
  for (Slot& slot : slots) {
    if (slot.state.load(std::memory_order_acquire) != kArmed)
      continue;
    switch (slot.action) {
      case OnSignal::remove_file:
        ::unlink(slot.path);
        break;
      case OnSignal::remove_folder:
        remove_flat_folder(slot.path);
        break;
      case OnSignal::restore:
        // A backup that is a second hard link of restore_to makes rename a successful no-op;
        // the unlink then drops the extra link (after a real rename it finds nothing).
        if (::rename(slot.path, slot.restore_to) == 0)
          ::unlink(slot.path);
        break;
    }
  }
  struct sigaction default_action {};
  default_action.sa_handler = SIG_DFL;
  ::sigemptyset(&default_action.sa_mask);
  ::sigaction(signal_number, &default_action, nullptr);
  errno = saved_errno;
  // Blocked while this handler runs, delivered with the default action when it returns.
  ::raise(signal_number);
}

// Installs the handler on each signal whose action is the default, at every arming (four
// sigaction calls, nothing next to a file write): a program, or a forked test, that resets a
// signal to its default later is covered again from its next write on.
void install_handlers() {
  for (const int signal_number : kCleanedSignals) {
    struct sigaction current {};
    if (::sigaction(signal_number, nullptr, &current) != 0 || current.sa_handler != SIG_DFL ||
        (current.sa_flags & SA_SIGINFO) != 0)
      continue;
    struct sigaction cleanup {};
    cleanup.sa_handler = on_signal;
    ::sigemptyset(&cleanup.sa_mask);
    for (const int other : kCleanedSignals)
      ::sigaddset(&cleanup.sa_mask, other);  // one cleanup at a time
    ::sigaction(signal_number, &cleanup, nullptr);
  }
  struct sigaction file_size {};
  if (::sigaction(SIGXFSZ, nullptr, &file_size) == 0 && file_size.sa_handler == SIG_DFL &&
      (file_size.sa_flags & SA_SIGINFO) == 0) {
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    ::sigemptyset(&ignore.sa_mask);
    ::sigaction(SIGXFSZ, &ignore, nullptr);
  }
}

// Copies `path` as an absolute path into `out`; false when it does not fit.
bool store_path(const std::filesystem::path& path, char (&out)[PATH_MAX]) {
  if (path.empty()) {
    out[0] = '\0';
    return true;
  }
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
  const std::string& text = ec ? path.native() : absolute.native();
  if (text.size() >= sizeof out)
    return false;
  std::memcpy(out, text.c_str(), text.size() + 1);
  return true;
}

}  // namespace

CleanupOnSignal::CleanupOnSignal(OnSignal action, const std::filesystem::path& path,
                                 const std::filesystem::path& restore_to) {
  install_handlers();
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!slots[static_cast<std::size_t>(i)].state.compare_exchange_strong(
            expected, kFilling, std::memory_order_acquire))
      continue;
    Slot& slot = slots[static_cast<std::size_t>(i)];
    slot.action = action;
    if (!store_path(path, slot.path) || !store_path(restore_to, slot.restore_to)) {
      slot.state.store(kFree, std::memory_order_release);
      throw InputError({path.string()}, "the path is too long to write to (PATH_MAX)");
    }
    slot.state.store(kArmed, std::memory_order_release);
    slot_ = i;
    return;
  }
  throw InputError({path.string()},
                   "more than 64 outputs are being written at once; cannot track this one");
}

CleanupOnSignal& CleanupOnSignal::operator=(CleanupOnSignal&& other) noexcept {
  if (this != &other) {
    disarm();
    slot_ = other.slot_;
    other.slot_ = -1;
  }
  return *this;
}

void CleanupOnSignal::disarm() noexcept {
  if (slot_ < 0)
    return;
  slots[static_cast<std::size_t>(slot_)].state.store(kFree, std::memory_order_release);
  slot_ = -1;
}

}  // namespace rtmor
