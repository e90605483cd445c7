freeboard_add_tests(test_unit_analyse LABEL unit
  SOURCES eruption_frames_test.cpp eruption_table_reader_test.cpp eruption_pooling_test.cpp vortex_pooling_test.cpp
  LIBS freeboard_analyse)
