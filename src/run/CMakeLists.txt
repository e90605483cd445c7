# run: the time loop of a case: the simulation (coupled or particles alone), its step, its outputs,
# checkpoints and resume (the output schedule and its writers), the stop signals, the progress
# line and run.log.
add_library(freeboard_run STATIC
  case_to_dem.cpp coupled_solver.cpp simulation.cpp run_checkpoint.cpp finished_run_averages.cpp
  run_log.cpp csv_log.cpp log_writers.cpp output_schedule.cpp probe_writer.cpp snapshot_writer.cpp gas_frame_writer.cpp
  checkpoint_writer.cpp run_journal.cpp progress_report.cpp run_summary.cpp progress_line.cpp stop_signal.cpp
  output_lock.cpp case_run.cpp)
target_link_libraries(freeboard_run PUBLIC freeboard_analyse freeboard_dem freeboard_flow freeboard_coupling)
