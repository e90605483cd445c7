# bench: the benchmarks behind `freeboard bench` (DEM engine, gas solver, coupled step, memory bandwidth).
add_library(freeboard_bench STATIC dem_benchmark.cpp flow_benchmark.cpp coupled_benchmark.cpp memory_benchmark.cpp)
target_link_libraries(freeboard_bench PUBLIC freeboard_run)
