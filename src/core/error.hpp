// Errors: the exception hierarchy and the always-on check macro.
//
// Input problems (case files, command line) throw CaseError, numerical health problems (NaN, overlap,
// CFL) throw SolverError, file problems throw IoError. Only main() catches them and chooses the exit
// code: 2 for CaseError, 1 otherwise. FREEBOARD_CHECK is always compiled in; FREEBOARD_ASSERT guards
// internal invariants and vanishes in release builds.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace freeboard {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct CaseError : Error {
  using Error::Error;
};
struct SolverError : Error {
  using Error::Error;
};
struct IoError : Error {
  using Error::Error;
};

}  // namespace freeboard

// Throws `ErrorType` with a message built by streaming: FREEBOARD_CHECK(x > 0, SolverError, "x = " << x).
#define FREEBOARD_CHECK(condition, ErrorType, message) \
  do {                                                 \
    if (!(condition)) {                                \
      std::ostringstream freeboard_check_stream;       \
      freeboard_check_stream << message;               \
      throw ErrorType(freeboard_check_stream.str());   \
    }                                                  \
  } while (false)

#ifdef NDEBUG
// The condition stays an unevaluated operand, so what only an assertion reads still counts as used.
#define FREEBOARD_ASSERT(condition) ((void)sizeof(!(condition)))
#else
#include <cassert>
#define FREEBOARD_ASSERT(condition) assert(condition)
#endif
