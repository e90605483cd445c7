// Build provenance: version, git hash and compiler flags, fixed at configure time.
//
// Printed at start-up and written into every output file's /run group so that a result can always be
// traced to the code that produced it.
#pragma once

#include <string>

namespace freeboard {

struct BuildInfo {
  std::string version;
  std::string git_hash;
  std::string build_flags;
};

const BuildInfo& build_info();

}  // namespace freeboard
