# diagnostics: bubbles, bed surface, eruptions, release patterns, vortices, time averages. Depends on
# core, dem and flow (it reads particles and gas fields, never steps them).
add_library(freeboard_diagnostics STATIC bubbles.cpp bubble_frame.cpp bubble_tracker.cpp connected_regions.cpp time_averages.cpp
  vortex_plane.cpp vortex_criteria.cpp vortex_cores.cpp vortex_tracker.cpp vortex_pairs.cpp vortex_frame.cpp
  particle_cell_velocity.cpp dome.cpp dome_shell.cpp eruption_analysis.cpp release_class.cpp release_features.cpp
  release_frequencies.cpp release_profile.cpp sampling_line_flux.cpp tracer_pocket.cpp eruption_vortex_match.cpp)
target_link_libraries(freeboard_diagnostics PUBLIC freeboard_dem freeboard_flow freeboard_core)
