# Google Benchmark suite (Debian libbenchmark-dev). Build with -DCW_BUILD_BENCH=ON in Release;
# `bash bench/run` does everything (build, C++ and Python suites, one table).
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
add_executable(cw_bench bench_stm.cpp bench_sici.cpp bench_burns.cpp bench_collision.cpp
                        bench_reference.cpp bench_monte_carlo.cpp bench_ss.cpp)
target_link_libraries(cw_bench PRIVATE cw::cw cw_simd cw_warnings benchmark::benchmark_main Threads::Threads)

# Peers: the CVODE reference (when SUNDIALS was found) and Boost.Odeint (header-only, Debian
# libboost-dev). Each is optional; its benchmarks are compiled out without it.
if(TARGET cw::reference)
  target_link_libraries(cw_bench PRIVATE cw::reference)
  target_compile_definitions(cw_bench PRIVATE CW_BENCH_HAS_CVODE=1)
else()
  target_compile_definitions(cw_bench PRIVATE CW_BENCH_HAS_CVODE=0)
endif()
find_package(Boost 1.66 QUIET)
if(Boost_FOUND)
  target_link_libraries(cw_bench PRIVATE Boost::headers)
  target_compile_definitions(cw_bench PRIVATE CW_BENCH_HAS_ODEINT=1)
else()
  message(STATUS "cw bench: Boost headers not found; the Boost.Odeint peers are not built")
  target_compile_definitions(cw_bench PRIVATE CW_BENCH_HAS_ODEINT=0)
endif()

# Instructions per state under callgrind (bench/count_instructions).
add_executable(instr_count instr_count.cpp)
target_link_libraries(instr_count PRIVATE cw::cw cw_simd cw_warnings)
