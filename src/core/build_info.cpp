// Build provenance, filled from compile definitions set in src/core/CMakeLists.txt and the git hash
// header written at build time (cmake/write_git_hash.cmake).
#include "core/build_info.hpp"

#include "core/git_hash.hpp"

namespace freeboard {

const BuildInfo& build_info() {
  static const BuildInfo info{FREEBOARD_VERSION, FREEBOARD_GIT_HASH, FREEBOARD_BUILD_FLAGS};
  return info;
}

}  // namespace freeboard
