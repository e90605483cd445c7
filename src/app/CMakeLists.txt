# app: main.cpp alone, the table of commands, each a few lines into run, analyse or bench.
add_executable(freeboard main.cpp)
target_link_libraries(freeboard PRIVATE freeboard_bench freeboard_run freeboard_analyse)
set_target_properties(freeboard PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
