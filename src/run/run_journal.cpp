#include "run/run_journal.hpp"

#include <cstdio>

#include "core/build_info.hpp"
#include "core/error.hpp"

namespace freeboard::run {

RunJournal::RunJournal(const std::filesystem::path& path) : m_path(path), m_out(path, std::ios::app) {
  FREEBOARD_CHECK(m_out.good(), IoError, "cannot open the run log '" << path.string() << "'");
}

void RunJournal::line(const std::string& text) {
  m_out << text << '\n';
  m_out.flush();
}

void RunJournal::banner(const io::RunProvenance& provenance, const RunStart& start) {
  const BuildInfo& build = build_info();
  char digest[32], origin[128];
  std::snprintf(digest, sizeof(digest), "%016llx", static_cast<unsigned long long>(fnv1a_64(provenance.case_text)));
  std::snprintf(origin, sizeof(origin), "%s at t = %.9g s, step %lld", start.is_resumed ? "resumed" : "fresh",
                start.time, static_cast<long long>(start.step));
  line("== freeboard run, " + io::utc_timestamp_now());
  line("version: " + build.version + " (git " + build.git_hash + ")");
  line("build flags: " + build.build_flags);
  line("command line: " + provenance.command_line);
  line("case: " + provenance.case_path + " (resolved text FNV-1a 64: " + digest + ")");
  line("threads: " + std::to_string(provenance.threads));
  line(std::string("start: ") + origin);
}

void RunJournal::progress(const std::string& text) { line("progress: " + text); }

void RunJournal::warning(const std::string& text) { line("warning: " + text); }

void RunJournal::note(const std::string& text) { line("note: " + text); }

void RunJournal::stop(const std::string& reason) { line("stop: " + reason); }

}  // namespace freeboard::run
