// The revision of the source tree the binary was built from: `git describe --always --dirty`,
// taken at every build (cmake/Revision.cmake), so a tree changed since says "-dirty".
#pragma once

namespace oit {
const char* git_revision();
}
