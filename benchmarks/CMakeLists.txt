find_package(benchmark REQUIRED)

# Against the compiled real-time library (calls into its explicit instantiations) ...
add_executable(unicycle_benchmarks bench_core.cpp)
target_link_libraries(unicycle_benchmarks PRIVATE unicycle::unicycle benchmark::benchmark)
# ... and header-only, where the compiler may inline the whole step.
add_executable(unicycle_benchmarks_headers bench_core.cpp)
target_link_libraries(unicycle_benchmarks_headers PRIVATE unicycle::headers benchmark::benchmark)
