// The names of the temporaries a write puts next to its output, and the cleaning of those a
// killed run left behind.
//
// For an output NAME in folder F, this process (PID) writes the new content as F/.NAME.tmp.PID,
// and, while it commits, may keep the old content as F/.NAME.old.tmp.PID (a backup, put back if
// the commit fails). Both are hidden siblings on the output's own file system, so the final
// rename is atomic. A run that SIGKILL or a power cut ended leaves them behind; SIGINT, SIGTERM
// and SIGHUP do not (support/signal_cleanup.hpp).
//
// The next write to the same output recognizes them by name and PID: a PID that is no longer
// alive (kill(pid, 0) fails with ESRCH), or this process's own PID (which no other live process
// can hold), marks a leftover. A leftover temporary is removed (a folder only while it holds
// nothing foreign, support/owned_folder.hpp); a leftover backup is put back when the output
// itself is missing (the run died between moving the old output aside and putting the new one
// in place) and removed otherwise. A PID reused by an unrelated live process keeps its leftover
// until that process ends. (An output named NAME.old has temporaries .NAME.old.tmp.PID, which
// read as backups of NAME: a dead one is put back as NAME when NAME is missing.)
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string_view>

namespace rtmor {

// F/.NAME.tmp.PID for the output F/NAME.
std::filesystem::path temporary_path(const std::filesystem::path& output);

// F/.NAME.old.tmp.PID for the output F/NAME.
std::filesystem::path backup_path(const std::filesystem::path& output);

// The PID that `digits` spell (1 to 9 decimal digits, positive); nothing otherwise.
std::optional<pid_t> parse_pid(std::string_view digits);

// True when no live process can have written a temporary tagged with `pid`: the PID is this
// process's own (the caller has not written it yet) or no process holds it.
bool left_by_a_dead_run(pid_t pid);

// Removes (or puts back) what killed runs left next to `output`, as described above. Best
// effort: what cannot be listed or removed is left as it is.
void clean_stale_temporaries(const std::filesystem::path& output);

}  // namespace rtmor
