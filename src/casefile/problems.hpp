// Problems found in a case file, collected and then reported together in one CaseError.
//
// Validation never stops at the first problem: every rule adds its finding here and the caller throws
// once, so a user fixes a case file in one round. Each line of the message reads
// `file:line: [section] key = value: rule`, sorted by line; problems with no place in the file (a rule
// broken by default values) come last, as `file: [section] key = value: rule`.
#pragma once

#include <string>
#include <vector>

namespace freeboard::casefile {

struct Problem {
  int line = 0;         // 1-based line in the case file; 0 when the value is not written in the file
  std::string subject;  // what is wrong: "[contact] restitution = 1.5", "[contakt]"
  std::string rule;     // why: "must be in (0, 1]"
};

using Problems = std::vector<Problem>;

// All problems as one text, one per line, sorted by line.
std::string format_problems(const Problems& problems, const std::string& source_name);

// Throws CaseError with format_problems() as message if there is any problem.
void throw_if_any(const Problems& problems, const std::string& source_name);

}  // namespace freeboard::casefile
