freeboard_add_tests(test_unit_diagnostics LABEL unit
  SOURCES time_averages_test.cpp bubbles_test.cpp
  LIBS freeboard_diagnostics)
