# app: the command line (CLI11): main.cpp with the table of commands, and one file per command group,
# each command a few lines into run, analyse or bench.
add_executable(freeboard main.cpp command_line.cpp run_commands.cpp analyse_commands.cpp bench_commands.cpp)
target_link_libraries(freeboard PRIVATE freeboard_bench freeboard_run freeboard_analyse CLI11::CLI11)
set_target_properties(freeboard PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
