// Run provenance: the group /run that every Freeboard output file carries.
//
// A snapshot or checkpoint must say which case, code and machine settings produced it, so that any
// figure can be traced back and a restart can be checked against its case. /run holds the resolved
// case file (every key with its final value, as TOML) as a string dataset, because it may exceed
// HDF5's 64 KiB attribute limit, and as attributes: the case file path, the code version, git hash
// and build flags (core/build_info.hpp), the number of OpenMP threads, the command line, and the
// file's creation time in UTC, ISO 8601 ("2024-05-01T12:34:56Z"). The layout is in src/io/README.md.
//
// Deliberately not here: reading /run back or comparing it with the current run; the restart logic
// (src/app) decides what must match.
#pragma once

#include <string>

#include "io/hdf5_file.hpp"

namespace freeboard::io {

// What the running program knows about itself beyond the compiled-in build information.
struct RunProvenance {
  std::string case_text;     // the resolved case file as TOML
  std::string case_path;     // the case file as given on the command line
  int threads = 1;           // OpenMP threads of the run
  std::string command_line;  // the full command line, arguments separated by spaces
};

// Creates group /run in `file` and writes the provenance and build information into it.
void write_run_provenance(const File& file, const RunProvenance& provenance);

// The current time in UTC as ISO 8601 with seconds, e.g. "2024-05-01T12:34:56Z".
std::string utc_timestamp_now();

}  // namespace freeboard::io
