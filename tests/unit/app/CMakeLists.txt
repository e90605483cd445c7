freeboard_add_tests(test_unit_app LABEL unit
  SOURCES finished_run_averages_test.cpp run_log_test.cpp eruption_frames_test.cpp eruption_table_reader_test.cpp eruption_pooling_test.cpp vortex_pooling_test.cpp
  LIBS freeboard_app)
