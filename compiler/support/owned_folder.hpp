// Which folders rtmor may replace whole: the ones it wrote itself.
//
// A folder output (a model folder: `rtmor discretize/reduce/convert -o DIR`) is written by
// replacing DIR, so that no file of an earlier output survives. That is only safe when
// everything in DIR is rtmor's: replacing `-o proj` where proj/ holds src/ and docs/ would delete
// them. So every folder rtmor writes gets a marker file, `.rtmor-output`, listing the files
// rtmor put there, and a folder may be replaced only when it is
//   - empty, or
//   - holds only the marker and the files the marker lists, or
//   - holds only regular files of a model folder (A.mtx, B.mtx, C.mtx, D.mtx, E.mtx,
//     signals.yaml, sample_time): an output of an rtmor version from before the marker.
// A file that is neither (a file of the user's, a subfolder, a symlink) makes the folder
// foreign, and the write is refused with the names that are in the way.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace rtmor {

// The marker's file name.
inline constexpr const char* kOutputMarker = ".rtmor-output";

// The marker's bytes for a folder holding `files` (names, in the map's order): two comment lines
// saying what the folder is, then one file name a line. Deterministic (no time, no version), so
// that the same output is the same bytes.
std::string output_marker_text(const std::map<std::string, std::string>& files);

// What in a folder is not rtmor's.
struct ForeignEntries {
  std::vector<std::string> names;  // in listing order, at most `limit`; a subfolder's ends in '/'
  std::string unlisted;            // why the folder could not be listed (then it counts as foreign)
  bool none() const { return names.empty() && unlisted.empty(); }
};

// The entries of `folder` that make it foreign; none() when rtmor may replace it.
ForeignEntries foreign_entries(const std::filesystem::path& folder, std::size_t limit = 4);

}  // namespace rtmor
