# app: the coupled-step orchestrator and a thin main.cpp (CLI).
add_library(freeboard_app STATIC bubble_log.cpp snapshot_analysis.cpp snapshot_series.cpp vortex_analysis.cpp vortex_tables.cpp eruption_snapshot_analysis.cpp eruption_monitor.cpp eruption_table.cpp eruption_table_reader.cpp eruption_pooling.cpp table_pooling.cpp vortex_pooling.cpp case_run.cpp case_to_dem.cpp finished_run_averages.cpp coupled_benchmark.cpp coupled_solver.cpp run_checkpoint.cpp run_log.cpp simulation.cpp dem_benchmark.cpp flow_benchmark.cpp progress_line.cpp stop_signal.cpp)
target_link_libraries(freeboard_app PUBLIC freeboard_dem freeboard_flow freeboard_coupling freeboard_diagnostics freeboard_io freeboard_casefile)
add_executable(freeboard main.cpp)
target_link_libraries(freeboard PRIVATE freeboard_app)
set_target_properties(freeboard PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
