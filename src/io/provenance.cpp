// Run provenance: see provenance.hpp.
#include "io/provenance.hpp"

#include <ctime>

#include "core/build_info.hpp"
#include "core/error.hpp"
#include "io/hdf5_attribute.hpp"
#include "io/hdf5_dataset.hpp"

namespace freeboard::io {

void write_run_provenance(const File& file, const RunProvenance& provenance) {
  const Group run = file.root().create_group("run");
  write_string_dataset(run, "case_text", provenance.case_text, {.unit = "1", .location = "global"});
  write_string_attribute(run, "case_path", provenance.case_path);
  write_string_attribute(run, "version", build_info().version);
  write_string_attribute(run, "git_hash", build_info().git_hash);
  write_string_attribute(run, "build_flags", build_info().build_flags);
  write_int64_attribute(run, "threads", provenance.threads);
  write_string_attribute(run, "command_line", provenance.command_line);
  write_string_attribute(run, "creation_time", utc_timestamp_now());
}

std::string utc_timestamp_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  // gmtime_r, not gmtime: the latter returns a pointer to shared static storage.
  FREEBOARD_CHECK(gmtime_r(&now, &utc) != nullptr, IoError, "cannot convert the current time to UTC");
  char text[32];
  const std::size_t length = std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return std::string(text, length);
}

}  // namespace freeboard::io
