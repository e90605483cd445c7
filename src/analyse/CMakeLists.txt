# analyse: post-processing over the outputs of runs (snapshots, gas frames, tables): bubbles and averages
# from snapshots, eruption release patterns, freeboard vortices, and the pooling of several runs' tables.
add_library(freeboard_analyse STATIC
  bubble_log.cpp snapshot_series.cpp snapshot_analysis.cpp
  eruption_monitor.cpp eruption_table.cpp eruption_table_reader.cpp eruption_snapshot_analysis.cpp eruption_pooling.cpp
  vortex_tables.cpp vortex_analysis.cpp vortex_pooling.cpp table_pooling.cpp)
target_link_libraries(freeboard_analyse PUBLIC freeboard_diagnostics freeboard_io freeboard_casefile)
