// The CaseError message of reading a case text, for tests that check what a bad case file reports.
#pragma once

#include <string>

#include "casefile/case_config.hpp"
#include "core/error.hpp"

namespace freeboard::testing {

// The message of the CaseError thrown by read_case_text(text, "case.toml"), or "(no error)".
inline std::string case_error_message(const std::string& text) {
  try {
    (void)casefile::read_case_text(text, "case.toml");
  } catch (const CaseError& error) {
    return error.what();
  }
  return "(no error)";
}

}  // namespace freeboard::testing
