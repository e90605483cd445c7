// Build provenance, filled from compile definitions set in src/core/CMakeLists.txt.
#include "core/build_info.hpp"

namespace freeboard {

const BuildInfo& build_info() {
  static const BuildInfo info{FREEBOARD_VERSION, FREEBOARD_GIT_HASH, FREEBOARD_BUILD_FLAGS};
  return info;
}

}  // namespace freeboard
