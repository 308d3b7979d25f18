# Google Benchmark suite (Debian libbenchmark-dev). Build with -DCW_BUILD_BENCH=ON in Release.
find_package(benchmark REQUIRED)
add_executable(cw_bench bench_stm.cpp)
target_link_libraries(cw_bench PRIVATE cw::cw cw_warnings benchmark::benchmark_main)
