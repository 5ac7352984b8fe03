#pragma once
// The versions of the image and video libraries linked in, for `freemorph --version` and bug
// reports.
#include <string>

namespace fm {

// e.g. "OpenImageIO 2.4.7, libavcodec 59.37.100, libavformat 59.27.100, libavutil 57.28.100",
// the versions loaded at run time.
std::string LibraryVersions();

}  // namespace fm
