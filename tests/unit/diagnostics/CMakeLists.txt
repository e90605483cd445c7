freeboard_add_tests(test_unit_diagnostics LABEL unit
  SOURCES time_averages_test.cpp bubbles_test.cpp vortex_detection_test.cpp vortex_tracking_test.cpp eruption_vortex_match_test.cpp
          release_features_test.cpp eruption_analysis_test.cpp particle_cell_velocity_test.cpp
  LIBS freeboard_diagnostics)
