// Where downloaded models live: $XDG_CACHE_HOME/oitbench, else ~/.cache/oitbench.
#pragma once

#include <filesystem>

namespace oit {

std::filesystem::path cache_dir();

}  // namespace oit
