cmake_minimum_required(VERSION 3.25)
project(freeboard VERSION 0.1.0 LANGUAGES C CXX)

# Release with -O3 unless the user chose otherwise; -march=native by default because the particle
# kernels are the whole cost of a run and benefit from the host's vector width.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(FREEBOARD_NATIVE "Compile for the host CPU (-march=native)" ON)
option(FREEBOARD_TESTS "Build the Catch2 test suite" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wpedantic)
# FREEBOARD_WERROR and FREEBOARD_SANITIZE: the variants CI builds (docs/house-checks.md).
include(cmake/house_checks.cmake)
# sqrt never needs to set errno here (arguments are non-negative by construction); without this flag
# every square root in the contact loop carries a compare-and-branch to a library call.
add_compile_options(-fno-math-errno)
if(FREEBOARD_NATIVE)
  add_compile_options(-march=native)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED COMPONENTS arkode nvecserial)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
if(FREEBOARD_TESTS)
  find_package(Catch2 2 REQUIRED)
endif()

# Provenance compiled into the binary: written to every output file and printed at start-up. The git
# hash is refreshed at every build (src/core/CMakeLists.txt), the flags at configure time.
string(TOUPPER "${CMAKE_BUILD_TYPE}" FREEBOARD_BUILD_TYPE_UPPER)
set(FREEBOARD_BUILD_FLAGS "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_BUILD_TYPE} ${CMAKE_CXX_FLAGS_${FREEBOARD_BUILD_TYPE_UPPER}} native=${FREEBOARD_NATIVE}")

# One library per src/ folder; each folder's CMakeLists names the folders it may depend on.
add_subdirectory(src/core)
add_subdirectory(src/dem)
add_subdirectory(src/flow)
add_subdirectory(src/scalar)
add_subdirectory(src/coupling)
add_subdirectory(src/diagnostics)
add_subdirectory(src/io)
add_subdirectory(src/casefile)
add_subdirectory(src/analyse)
add_subdirectory(src/run)
add_subdirectory(src/bench)
add_subdirectory(src/app)

if(FREEBOARD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
