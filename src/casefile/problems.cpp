// Reporting of collected case-file problems (see problems.hpp).
#include "casefile/problems.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace freeboard::casefile {

std::string format_problems(const Problems& problems, const std::string& source_name) {
  Problems sorted = problems;
  // toml++ tables iterate alphabetically, so file order has to be restored here.
  std::stable_sort(sorted.begin(), sorted.end(), [](const Problem& a, const Problem& b) {
    if ((a.line == 0) != (b.line == 0)) return b.line == 0;
    return a.line < b.line;
  });
  std::string text;
  for (const Problem& problem : sorted) {
    if (!text.empty()) text += '\n';
    text += source_name;
    if (problem.line > 0) {
      text += ':';
      text += std::to_string(problem.line);
    }
    text += ": " + problem.subject + ": " + problem.rule;
  }
  return text;
}

void throw_if_any(const Problems& problems, const std::string& source_name) {
  if (!problems.empty()) throw CaseError(format_problems(problems, source_name));
}

}  // namespace freeboard::casefile
