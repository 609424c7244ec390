#include "support/output_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <set>
#include <system_error>

#include "support/errors.hpp"
#include "support/output_target.hpp"
#include "support/owned_folder.hpp"
#include "support/posix_write.hpp"
#include "support/signal_cleanup.hpp"
#include "support/temporary_names.hpp"

namespace rtmor {
namespace fs = std::filesystem;

namespace {

testing::WriteHook write_hook = nullptr;

void call_hook(testing::WriteStage stage, const fs::path& output) {
  if (write_hook != nullptr)
    write_hook(stage, output);
}

fs::path folder_of(const fs::path& path) {
  return path.parent_path().empty() ? fs::path(".") : path.parent_path();
}

// How the new file is created: with the permission bits of the file it replaces, if any.
NewFile new_file_like(const OutputTarget& target) {
  NewFile how;
  if (target.kind != PathKind::absent) {
    how.mode = target.mode;
    how.preserve_mode = true;
  }
  return how;
}

// As root, gives the new file the owner of the one it replaces (a root-run rig PC must not turn
// a user's output into root's). Best effort: a failure leaves root's, which is still readable.
void keep_owner(const fs::path& temporary, const OutputTarget& target) {
  if (target.kind != PathKind::absent && ::geteuid() == 0 &&
      ::chown(temporary.c_str(), target.owner, target.group) != 0) {
    // Left owned by root.
  }
}

// One file of a commit and how far it got.
struct PendingFile {
  fs::path shown;  // as the user named it
  OutputTarget target;
  fs::path temporary;
  fs::path backup;
  CleanupOnSignal remove_temporary;
  CleanupOnSignal undo_commit;  // puts the backup back, or removes a file that was not there
  bool backup_made = false;
  bool committed = false;
};

// Throws when the output is no longer what was inspected before the temporaries were written
// (the same regular file, or nothing), so that a commit never renames over, or moves aside,
// something that appeared in the meantime (a folder, a FIFO, another file).
void check_unchanged(const PendingFile& file) {
  struct stat st {};
  const bool present = ::lstat(file.target.path.c_str(), &st) == 0;
  const bool unchanged = file.target.kind == PathKind::absent
                             ? !present && errno == ENOENT
                             : present && S_ISREG(st.st_mode) && st.st_dev == file.target.device &&
                                   st.st_ino == file.target.inode;
  if (!unchanged)
    throw InputError({file.shown.string()},
                     "changed while rtmor was writing it (something else is there now); nothing "
                     "was written");
}

// Keeps the old file as the backup while the new one is renamed over it: a second hard link,
// so the output path never goes missing; moved aside when the file system has no hard links.
void keep_backup(PendingFile& file) {
  file.backup = backup_path(file.target.path);
  file.undo_commit = CleanupOnSignal(OnSignal::restore, file.backup, file.target.path);
  if (::link(file.target.path.c_str(), file.backup.c_str()) != 0 &&
      ::rename(file.target.path.c_str(), file.backup.c_str()) != 0) {
    const int error = errno;
    file.undo_commit.disarm();
    throw InputError({file.shown.string()},
                     "cannot keep the old file while replacing it: " + describe_errno(error));
  }
  file.backup_made = true;
}

// Undoes a commit that failed: the files renamed into place get their old content back (or are
// removed when there was none), and every temporary and backup goes.
void roll_back(std::vector<PendingFile>& files) {
  for (PendingFile& file : files) {
    if (file.committed) {
      if (file.backup_made)
        ::rename(file.backup.c_str(), file.target.path.c_str());
      else
        ::unlink(file.target.path.c_str());
    } else {
      ::unlink(file.temporary.c_str());
      if (file.backup_made && ::rename(file.backup.c_str(), file.target.path.c_str()) == 0)
        ::unlink(file.backup.c_str());  // a hard link to the same file: rename did nothing
    }
    file.undo_commit.disarm();
    file.remove_temporary.disarm();
  }
}

// Renames every staged file into place, in order; on a failure rolls back and throws.
void commit(std::vector<PendingFile>& files) {
  const bool several = files.size() > 1;
  for (PendingFile& file : files) {
    call_hook(testing::WriteStage::before_rename, file.shown);
    try {
      check_unchanged(file);
      if (several && file.target.kind == PathKind::regular_file)
        keep_backup(file);
      else if (several)
        file.undo_commit = CleanupOnSignal(OnSignal::remove_file, file.target.path);
    } catch (...) {
      roll_back(files);
      throw;
    }
    if (::rename(file.temporary.c_str(), file.target.path.c_str()) != 0) {
      const int error = errno;
      roll_back(files);
      throw InputError({file.shown.string()},
                       "cannot put the new file in place: " + describe_errno(error));
    }
    file.committed = true;
    file.remove_temporary.disarm();
  }
}

}  // namespace

void write_file_atomically(const fs::path& path, std::string_view bytes) {
  write_files_atomically({{path, bytes}});
}

void write_files_atomically(const std::vector<OutputFile>& outputs) {
  std::vector<PendingFile> files(outputs.size());
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    files[i].shown = outputs[i].path;
    files[i].target = file_output_target(outputs[i].path);
  }
  for (PendingFile& file : files) {
    create_output_folder(file.target.path.parent_path(), file.shown);
    clean_stale_temporaries(file.target.path);
  }
  try {
    for (std::size_t i = 0; i < files.size(); ++i) {
      PendingFile& file = files[i];
      file.temporary = temporary_path(file.target.path);
      file.remove_temporary = CleanupOnSignal(OnSignal::remove_file, file.temporary);
      write_new_file(file.temporary, outputs[i].bytes, new_file_like(file.target), file.shown);
      keep_owner(file.temporary, file.target);
    }
    call_hook(testing::WriteStage::staged, files.empty() ? fs::path() : files.front().shown);
  } catch (...) {
    roll_back(files);
    throw;
  }
  commit(files);
  std::set<fs::path> folders;
  for (const PendingFile& file : files)
    folders.insert(folder_of(file.target.path));
  for (const fs::path& folder : folders)
    sync_folder(folder);
  for (PendingFile& file : files) {
    if (file.backup_made)
      ::unlink(file.backup.c_str());
    file.undo_commit.disarm();
  }
}

namespace {

// Puts the staged folder `temporary` in place of the existing folder `target`. The old folder
// ends up at `temporary` (exchange) or at its backup name (fallback), and is removed.
void replace_folder(const fs::path& temporary, const OutputTarget& target, const fs::path& shown) {
  if (::renameat2(AT_FDCWD, temporary.c_str(), AT_FDCWD, target.path.c_str(), RENAME_EXCHANGE) ==
      0) {
    std::error_code ec;
    fs::remove_all(temporary, ec);
    return;
  }
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) {
    const int error = errno;
    throw InputError({shown.string()},
                     "cannot put the new folder in place: " + describe_errno(error));
  }
  // No atomic exchange on this file system: move the old folder aside, then put the new one in.
  const fs::path backup = backup_path(target.path);
  CleanupOnSignal put_back(OnSignal::restore, backup, target.path);
  if (::rename(target.path.c_str(), backup.c_str()) != 0) {
    const int error = errno;
    throw InputError({shown.string()},
                     "cannot move the old folder aside: " + describe_errno(error));
  }
  if (::rename(temporary.c_str(), target.path.c_str()) != 0) {
    const int error = errno;
    ::rename(backup.c_str(), target.path.c_str());
    throw InputError({shown.string()},
                     "cannot put the new folder in place: " + describe_errno(error));
  }
  put_back = CleanupOnSignal(OnSignal::remove_folder, backup);
  std::error_code ec;
  fs::remove_all(backup, ec);
}

}  // namespace

void write_folder_atomically(const fs::path& dir, const std::map<std::string, std::string>& files) {
  const OutputTarget target = folder_output_target(dir);
  create_output_folder(target.path.parent_path(), dir);
  clean_stale_temporaries(target.path);
  const fs::path temporary = temporary_path(target.path);
  CleanupOnSignal remove_temporary(OnSignal::remove_folder, temporary);
  try {
    if (::mkdir(temporary.c_str(), 0777) != 0) {
      const int error = errno;
      throw InputError({dir.string()}, "cannot create the folder: " + describe_errno(error));
    }
    if (target.kind != PathKind::absent && ::chmod(temporary.c_str(), target.mode) != 0) {
      // Left with the default permissions.
    }
    write_new_file(temporary / kOutputMarker, output_marker_text(files), {}, dir / kOutputMarker);
    for (const auto& [name, bytes] : files)
      write_new_file(temporary / name, bytes, {}, dir / name);
    sync_folder(temporary);
    call_hook(testing::WriteStage::staged, dir);
    call_hook(testing::WriteStage::before_rename, dir);
    // Checked again: what was put there while the files were written must not be swapped out
    // and deleted with the old folder.
    const OutputTarget now = folder_output_target(dir);
    if (now.path != target.path)
      throw InputError({dir.string()}, "changed while rtmor was writing it; nothing was written");
    if (now.kind == PathKind::absent) {
      if (::rename(temporary.c_str(), target.path.c_str()) != 0) {
        const int error = errno;
        throw InputError({dir.string()},
                         "cannot put the new folder in place: " + describe_errno(error));
      }
    } else {
      replace_folder(temporary, now, dir);
    }
  } catch (...) {
    std::error_code ec;
    fs::remove_all(temporary, ec);
    throw;
  }
  sync_folder(folder_of(target.path));
}

void check_output_file(const fs::path& path) {
  file_output_target(path);
}

void check_output_folder(const fs::path& dir) {
  folder_output_target(dir);
}

namespace testing {

void set_write_hook(WriteHook hook) {
  write_hook = hook;
}

}  // namespace testing
}  // namespace rtmor
