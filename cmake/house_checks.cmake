# Build variants used by the house checks (docs/house-checks.md).
#
# FREEBOARD_WERROR: every compiler warning of the project's own code is an error. CI builds Release this
# way; the warnings themselves are chosen in the top CMakeLists.txt (-Wall -Wextra -Wpedantic).
#
# FREEBOARD_SANITIZE: AddressSanitizer and UndefinedBehaviorSanitizer, with assertions on (no -DNDEBUG, so
# FREEBOARD_ASSERT is live) and -O1 -g so that reports carry usable stacks at a tolerable speed. An
# undefined-behaviour report aborts the test (-fno-sanitize-recover) instead of scrolling past. The
# flags replace those of the build type, whatever CMAKE_BUILD_TYPE says, so that a Release cache
# cannot bring -O3 -DNDEBUG back in; use a build directory of its own (build-sanitize).

option(FREEBOARD_WERROR "Treat compiler warnings as errors (-Werror)" OFF)
option(FREEBOARD_SANITIZE "AddressSanitizer + UndefinedBehaviorSanitizer build with assertions on" OFF)

if(FREEBOARD_WERROR)
  add_compile_options(-Werror)
endif()

if(FREEBOARD_SANITIZE)
  # In the build type's flags (not add_compile_options) so that the provenance string of the binary,
  # built from them, says that it is a sanitizer build.
  set(freeboard_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined)
  list(JOIN freeboard_sanitize_flags " " freeboard_sanitize_string)
  string(TOUPPER "${CMAKE_BUILD_TYPE}" freeboard_sanitize_type)
  set(CMAKE_CXX_FLAGS_${freeboard_sanitize_type} "-O1 -g -fno-omit-frame-pointer ${freeboard_sanitize_string}")
  set(CMAKE_C_FLAGS_${freeboard_sanitize_type} "-O1 -g -fno-omit-frame-pointer ${freeboard_sanitize_string}")
  add_link_options(${freeboard_sanitize_flags})
endif()
