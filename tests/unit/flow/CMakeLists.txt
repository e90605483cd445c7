freeboard_add_tests(test_unit_flow LABEL unit
  SOURCES unknown_numbering_test.cpp boundary_fill_test.cpp health_check_test.cpp linear_system_test.cpp
  LIBS freeboard_flow)
# The solver test instantiates Eigen's sparse solvers, which trip GCC 12's false maybe-uninitialized
# inside its AVX-512 intrinsics (see src/flow/CMakeLists.txt).
target_compile_options(test_unit_flow PRIVATE -Wno-maybe-uninitialized)
