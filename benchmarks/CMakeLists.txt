find_package(benchmark REQUIRED)

add_executable(unicycle_benchmarks bench_core.cpp bench_header_only.cpp bench_trajectory.cpp)
target_link_libraries(unicycle_benchmarks PRIVATE unicycle::unicycle benchmark::benchmark)
