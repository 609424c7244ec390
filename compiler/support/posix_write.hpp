// The POSIX calls under every rtmor writer: creating a new file, writing all of its bytes,
// flushing it to the disk, and the text of a failed call's errno.
//
// Why plain POSIX and not std::ofstream: a stream reports a full disk as "writing failed" with
// no reason, and it cannot fsync. rig PCs lose power, and a rename is only a safe commit when the
// renamed file's bytes are on the disk before the rename is (fsync first).
//
// Every failure is an InputError naming `shown`, the output the user asked for, never the
// temporary that was being written: "out.json: cannot write the file: no space left on device".
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <string_view>

namespace rtmor {

// The reason for a failed call, in lower case, for a message: "no space left on device"
// (ENOSPC), "disk quota exceeded" (EDQUOT), "file too large for the file system or for this
// process's file-size limit" (EFBIG), otherwise strerror's text.
std::string describe_errno(int error);

// How write_new_file leaves the file.
struct NewFile {
  mode_t mode = 0666;          // permission bits (the umask applies when `preserve_mode` is false)
  bool preserve_mode = false;  // set exactly `mode` (the bits of the file being replaced)
  bool sync = true;            // fsync before closing (false for scratch files)
};

// Creates `path`, which must not exist (O_EXCL; a symlink there is not followed), writes `bytes`
// (retrying short writes and EINTR), fsyncs it when asked and closes it, checking close's result
// too (NFS reports write errors there). On any failure the partial file is removed and an
// InputError naming `shown` says what failed and why.
void write_new_file(const std::filesystem::path& path, std::string_view bytes, const NewFile& how,
                    const std::filesystem::path& shown);

// fsync of a folder, so that the renames and creations in it reach the disk. Best effort: some
// file systems cannot sync a folder (EINVAL), and the files themselves are already synced.
void sync_folder(const std::filesystem::path& folder);

}  // namespace rtmor
