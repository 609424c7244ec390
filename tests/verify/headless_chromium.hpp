// Loads a local HTML file in headless Chromium (Debian's /usr/bin/chromium) and returns the DOM
// after the page's scripts ran, or nothing when no Chromium is installed.
//
// The flags keep the browser from touching the network or the user's profile: a fresh
// --user-data-dir per call, no sync, no component updates, no background networking; the
// virtual time budget lets the page's scripts finish before the DOM is dumped.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace rtmor::test {

inline std::optional<std::string> chromium_path() {
  for (const char* candidate : {"/usr/bin/chromium", "/usr/bin/chromium-browser"}) {
    if (std::filesystem::exists(candidate))
      return std::string(candidate);
  }
  return std::nullopt;
}

inline std::string chromium_flags(const TempDir& profile) {
  return " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
         " --disable-background-networking --disable-component-update --disable-sync"
         " --virtual-time-budget=10000 --user-data-dir='" +
         profile.path().string() + "'";
}

// The DOM after load (`--dump-dom`), with the browser's stderr in `log`.
inline std::optional<CommandResult> chromium_dump_dom(const std::filesystem::path& html) {
  const auto chromium = chromium_path();
  if (!chromium)
    return std::nullopt;
  TempDir profile;
  return run_command("'" + *chromium + "'" + chromium_flags(profile) +
                     " --enable-logging=stderr --v=0 --dump-dom 'file://" +
                     std::filesystem::absolute(html).string() + "'");
}

// A PNG screenshot of the page at the given window size.
inline std::optional<CommandResult> chromium_screenshot(const std::filesystem::path& html,
                                                        const std::filesystem::path& png, int width,
                                                        int height) {
  const auto chromium = chromium_path();
  if (!chromium)
    return std::nullopt;
  TempDir profile;
  return run_command("'" + *chromium + "'" + chromium_flags(profile) + " --hide-scrollbars" +
                     " --window-size=" + std::to_string(width) + "," + std::to_string(height) +
                     " --screenshot='" + std::filesystem::absolute(png).string() + "' 'file://" +
                     std::filesystem::absolute(html).string() + "'");
}

}  // namespace rtmor::test
