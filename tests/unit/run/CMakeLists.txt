freeboard_add_tests(test_unit_run LABEL unit
  SOURCES finished_run_averages_test.cpp run_log_test.cpp output_schedule_test.cpp csv_log_test.cpp run_journal_test.cpp
          case_to_dem_test.cpp
  LIBS freeboard_run)
