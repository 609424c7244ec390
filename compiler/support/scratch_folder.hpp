// A private folder for work files that are not outputs (the driver that `rtmor compare`
// compiles and runs), removed with everything in it when the object goes out of scope, when an
// exception passes, and when SIGINT, SIGTERM or SIGHUP ends the process.
//
// It is created with mkdtemp (mode 0700) under the system temporary folder as
// rtmor-PURPOSE-PID-XXXXXX. The folders of the same purpose that killed runs left there (dead
// PID, owned by this user, holding only files) are removed first, so that SIGKILLed runs do not
// fill /tmp.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "support/signal_cleanup.hpp"

namespace rtmor {

class ScratchFolder {
 public:
  // Throws InputError naming the system temporary folder when the folder cannot be created.
  explicit ScratchFolder(const std::string& purpose);
  ~ScratchFolder();
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

  // Writes the work file `name` in the folder; not fsynced (work files need not survive a power
  // cut). Throws InputError naming the file, with the reason.
  void write(const std::string& name, std::string_view bytes) const;

 private:
  std::filesystem::path path_;
  CleanupOnSignal remove_on_signal_;
};

}  // namespace rtmor
