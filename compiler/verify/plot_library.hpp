// The plotting library of the HTML report: dygraphs 2.x (https://dygraphs.com, MIT licence),
// from Debian's libjs-dygraphs (/usr/share/javascript/dygraphs), embedded into the executable at
// build time (cmake/RtmorEmbedFile.cmake) so that reports are standalone and open offline.
#pragma once

#include <string_view>

namespace rtmor {

// dygraph.min.js and dygraph.min.css, byte for byte.
std::string_view dygraphs_script();
std::string_view dygraphs_stylesheet();

}  // namespace rtmor
