freeboard_add_tests(test_unit_scalar LABEL unit
  SOURCES tracer_input_test.cpp tracer_uniform_test.cpp tracer_budget_test.cpp tracer_boundedness_test.cpp
          tracer_restart_test.cpp tracer_injection_test.cpp
  LIBS freeboard_scalar)
