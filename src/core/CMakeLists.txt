# core: shared vocabulary, depends on nothing.
add_library(freeboard_core STATIC build_info.cpp)
target_include_directories(freeboard_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(freeboard_core PRIVATE
  FREEBOARD_VERSION="${PROJECT_VERSION}"
  FREEBOARD_GIT_HASH="${FREEBOARD_GIT_HASH}"
  FREEBOARD_BUILD_FLAGS="${FREEBOARD_BUILD_FLAGS}")
