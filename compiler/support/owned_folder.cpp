#include "support/owned_folder.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <set>
#include <string_view>
#include <system_error>

#include "support/posix_write.hpp"

namespace rtmor {
namespace fs = std::filesystem;

namespace {

// The files of a model folder as every rtmor version wrote it (io/model_folder.hpp);
// `sample_time` is the name the issue lists for a period stored on its own.
constexpr std::array<std::string_view, 7> kModelFolderFiles = {
    "A.mtx", "B.mtx", "C.mtx", "D.mtx", "E.mtx", "signals.yaml", "sample_time"};

constexpr std::string_view kMarkerHeader =
    "# Written by rtmor. rtmor replaces this folder whole when it writes here again, but only\n"
    "# while it holds nothing but this file and the files listed below.\n";

// Marker files are a few hundred bytes; anything much larger is not one.
constexpr std::streamsize kMarkerLimit = 1 << 16;

// The names a marker in `folder` lists; empty when there is no readable marker of rtmor's.
std::set<std::string> names_in_marker(const fs::path& folder) {
  std::error_code ec;
  const fs::path marker = folder / kOutputMarker;
  if (!fs::is_regular_file(fs::symlink_status(marker, ec)))
    return {};
  std::ifstream in(marker, std::ios::binary);
  std::string text(static_cast<std::size_t>(kMarkerLimit), '\0');
  in.read(text.data(), kMarkerLimit);
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.compare(0, kMarkerHeader.size(), kMarkerHeader) != 0)
    return {};
  std::set<std::string> names;
  std::size_t start = kMarkerHeader.size();
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    if (end > start)
      names.insert(text.substr(start, end - start));
    start = end + 1;
  }
  return names;
}

}  // namespace

std::string output_marker_text(const std::map<std::string, std::string>& files) {
  std::string text(kMarkerHeader);
  for (const auto& entry : files)
    text += entry.first + "\n";
  return text;
}

ForeignEntries foreign_entries(const fs::path& folder, std::size_t limit) {
  const std::set<std::string> listed = names_in_marker(folder);
  ForeignEntries foreign;
  std::error_code ec;
  fs::directory_iterator it(folder, ec);
  for (const fs::directory_iterator end; !ec && it != end && foreign.names.size() < limit;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const fs::file_type type = it->symlink_status(ec).type();
    const bool ours = type == fs::file_type::regular &&
                      (name == kOutputMarker || listed.contains(name) ||
                       std::find(kModelFolderFiles.begin(), kModelFolderFiles.end(), name) !=
                           kModelFolderFiles.end());
    if (!ours)
      foreign.names.push_back(type == fs::file_type::directory ? name + "/" : name);
  }
  if (ec)
    foreign.unlisted = describe_errno(ec.value());
  return foreign;
}

}  // namespace rtmor
