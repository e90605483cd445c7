# dem: particles, contact models, neighbour search, walls, integrators; never sees the gas grid.
add_library(freeboard_dem STATIC
  particles.cpp walls.cpp cell_grid.cpp neighbour_list.cpp contact_forces.cpp damping_calibration.cpp impact_replica.cpp integrators.cpp
  dem_solver.cpp filling.cpp bed_measures.cpp settling.cpp species.cpp species_contact.cpp particle_list.cpp)
target_link_libraries(freeboard_dem PUBLIC freeboard_core OpenMP::OpenMP_CXX)
