freeboard_add_tests(test_unit_app LABEL unit
  SOURCES run_log_test.cpp eruption_frames_test.cpp eruption_table_reader_test.cpp
  LIBS freeboard_app)
