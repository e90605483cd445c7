# io: HDF5 files (RAII), particle snapshots, DEM checkpoints and the XDMF index; depends on dem, flow, scalar, diagnostics and core.
add_library(freeboard_io STATIC
  hdf5_file.cpp
  hdf5_type.cpp
  hdf5_attribute.cpp
  hdf5_dataset.cpp
  atomic_file.cpp
  provenance.cpp
  particle_snapshot.cpp
  particle_list_file.cpp
  dem_checkpoint.cpp
  compact_checkpoint.cpp
  gas_checkpoint.cpp
  grid_datasets.cpp
  average_fields.cpp
  column_table.cpp
  bubble_checkpoint.cpp
  gas_fields.cpp
  tracer_checkpoint.cpp
  tracer_fields.cpp
  appended_text_file.cpp
  xdmf_series.cpp)
target_link_libraries(freeboard_io PUBLIC freeboard_dem freeboard_flow freeboard_scalar freeboard_diagnostics freeboard_core)
# HDF5 is public: the headers expose hid_t, and tests walk files with the C API.
if(TARGET hdf5::hdf5)
  target_link_libraries(freeboard_io PUBLIC hdf5::hdf5)
else()
  target_include_directories(freeboard_io SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
  target_compile_definitions(freeboard_io PUBLIC ${HDF5_DEFINITIONS})
  target_link_libraries(freeboard_io PUBLIC ${HDF5_LIBRARIES})
endif()
