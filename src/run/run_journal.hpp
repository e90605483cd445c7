// RunJournal: run.log in the output folder, the human record of every start of a run.
//
// Appended across resumes, one block per start: a banner (UTC time, freeboard version, git hash and
// build flags, the command line, the case file path and the FNV-1a 64-bit digest of the resolved case
// text, the thread count, and whether the run is fresh or resumed and from what time), then the
// progress lines (run/progress_report.hpp), every warning and note, and the reason the run stopped. Each line is
// flushed as it is written, so a killed run's log ends at its last report. Knows text, not the loop.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "core/digest.hpp"
#include "io/provenance.hpp"

namespace freeboard::run {

struct RunStart {
  bool is_resumed = false;
  double time = 0.0;      // the simulated time the run starts from [s]
  std::int64_t step = 0;  // and its step count (DEM steps)
};

class RunJournal {
 public:
  // Opens `path` for appending (creating it).
  explicit RunJournal(const std::filesystem::path& path);

  void banner(const io::RunProvenance& provenance, const RunStart& start);
  void progress(const std::string& line);
  void warning(const std::string& text);
  void note(const std::string& text);
  void stop(const std::string& reason);

 private:
  void line(const std::string& text);

  std::filesystem::path m_path;
  std::ofstream m_out;
};

}  // namespace freeboard::run
