#include "scenes/cache.hpp"

#include <cstdlib>

namespace oit {

std::filesystem::path cache_dir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return std::filesystem::path(xdg) / "oitbench";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".cache" / "oitbench";
  return std::filesystem::temp_directory_path() / "oitbench-cache";
}

}  // namespace oit
