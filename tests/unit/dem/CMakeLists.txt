freeboard_add_tests(test_unit_dem LABEL unit
  SOURCES neighbour_list_test.cpp cell_grid_test.cpp determinism_test.cpp contact_law_test.cpp
          damping_calibration_test.cpp filling_test.cpp locality_sort_test.cpp
  LIBS freeboard_dem)
