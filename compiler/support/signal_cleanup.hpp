// What rtmor undoes when SIGINT, SIGTERM or SIGHUP ends it in the middle of a write: the
// temporaries it created are removed, and a file it had moved aside is put back.
//
// Why: without this, a Ctrl-C during a model-folder write left a hidden `.NAME.tmp.PID` folder
// of tens of megabytes behind for good, and a signal in the middle of a multi-file commit left
// the outputs half old, half new.
//
// How: a registry of fixed size, allocated before anything is written (static storage: no
// allocation in the handler), each slot an action on one absolute path. A writer arms a slot
// before it creates the path (CleanupOnSignal) and disarms it when the path is gone or has been
// committed. The handler, installed when a slot is armed, does the armed actions with
// async-signal-safe calls only (unlink, rename, rmdir, open, getdents64 through syscall, close),
// restores the default action and re-raises the signal, so the process still ends as the
// signal says (the parent sees "killed by SIGTERM", not an exit code).
//
// The handler is installed only over the default action (checked at every arming): a program that
// handles SIGINT itself (a rig loop stopping on Ctrl-C) keeps its handler, finishes or abandons its
// write, and the writer's own destructors clean up. A signal that is ignored stays ignored. At the
// same arming SIGXFSZ, when at its default (end the process with a core dump), is set to be
// ignored, so that a write beyond the process's file-size limit fails with EFBIG and the message
// names the output instead of the process dying with a temporary left behind.
//
// A folder is removed one level deep: rtmor's temporary folders are flat (a model folder, the
// scratch folder of `rtmor compare`).
#pragma once

#include <filesystem>

namespace rtmor {

// The action taken on a slot's path when a signal ends the process.
enum class OnSignal {
  remove_file,    // unlink(path)
  remove_folder,  // unlink every entry of path, then rmdir(path)
  restore,        // rename(path, restore_to): put a file or folder moved aside back in place
};

// One armed slot; disarmed by the destructor or by disarm(). Move-only.
class CleanupOnSignal {
 public:
  CleanupOnSignal() = default;
  // Arms a slot; throws InputError naming `path` when the path does not fit a slot (longer than
  // PATH_MAX) or every slot is armed (more than 64 outputs in flight at once).
  CleanupOnSignal(OnSignal action, const std::filesystem::path& path,
                  const std::filesystem::path& restore_to = {});
  ~CleanupOnSignal() { disarm(); }
  CleanupOnSignal(CleanupOnSignal&& other) noexcept : slot_(other.slot_) { other.slot_ = -1; }
  CleanupOnSignal& operator=(CleanupOnSignal&& other) noexcept;
  CleanupOnSignal(const CleanupOnSignal&) = delete;
  CleanupOnSignal& operator=(const CleanupOnSignal&) = delete;

  void disarm() noexcept;
  bool armed() const noexcept { return slot_ >= 0; }

 private:
  int slot_ = -1;
};

}  // namespace rtmor
