#include "run/run_log.hpp"

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace freeboard::run {

namespace {

// The time in column `time_column` of a complete row, or nothing when the row is cut off or malformed.
std::optional<double> row_time(const std::string& row, int time_column) {
  std::size_t start = 0;
  for (int column = 0; column < time_column; ++column) {
    start = row.find(',', start);
    if (start == std::string::npos) return std::nullopt;
    ++start;
  }
  const char* begin = row.c_str() + start;
  char* end = nullptr;
  const double time = std::strtod(begin, &end);
  if (end == begin || (*end != ',' && *end != '\0')) return std::nullopt;
  return time;
}

// The header and the complete rows of `path` of the steps up to `resume`'s, rewritten in place.
void cut_back(const std::filesystem::path& path, const std::string& header, int time_column, LogResume resume) {
  const double last_row_time = resume.time + 0.5 * resume.step_length;
  std::ifstream in(path, std::ios::binary);
  FREEBOARD_CHECK(in.good(), IoError, "cannot read the log '" << path.string() << "' to resume it");
  std::string first;
  std::getline(in, first);
  FREEBOARD_CHECK(first + "\n" == header, IoError,
                  "the log '" << path.string() << "' has the header '" << first << "', not that of this run");
  std::vector<std::string> kept;
  std::string row;
  // A row is complete when a newline ends it: getline at the end of a cut-off file sets eof.
  while (std::getline(in, row) && !in.eof()) {
    const std::optional<double> time = row_time(row, time_column);
    if (time && *time < last_row_time) kept.push_back(row);
  }
  in.close();
  io::write_text_atomically(path, [&](std::ostream& out) {
    out << header;
    for (const std::string& line : kept) out << line << '\n';
  });
}

}  // namespace

std::ofstream open_run_log(const std::filesystem::path& path, const char* header, int time_column,
                           std::optional<LogResume> resume) {
  const bool continues = resume && std::filesystem::exists(path);
  if (continues) cut_back(path, header, time_column, *resume);
  std::ofstream log(path, continues ? std::ios::app : std::ios::trunc);
  FREEBOARD_CHECK(log.good(), IoError, "cannot open the log '" << path.string() << "'");
  if (!continues) log << header;
  return log;
}

}  // namespace freeboard::run
