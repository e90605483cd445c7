freeboard_add_tests(test_unit_io LABEL unit
  SOURCES
    test_hdf5_file.cpp
    test_atomic_file.cpp
    test_provenance.cpp
    test_particle_snapshot.cpp
    test_particle_list_file.cpp
    test_dem_checkpoint.cpp
    test_compact_checkpoint.cpp
    test_xdmf_series.cpp
    test_dem_restart.cpp
    test_gas_output.cpp
    test_column_table.cpp
    test_xdmf_append.cpp
  LIBS freeboard_io)
