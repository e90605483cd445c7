# run: the time loop of a case: the simulation (coupled or particles alone), its step, its outputs,
# checkpoints and resume, the stop signals and the progress line.
add_library(freeboard_run STATIC
  case_to_dem.cpp coupled_solver.cpp simulation.cpp run_checkpoint.cpp finished_run_averages.cpp
  run_log.cpp progress_line.cpp stop_signal.cpp case_run.cpp)
target_link_libraries(freeboard_run PUBLIC freeboard_analyse freeboard_dem freeboard_flow freeboard_coupling)
