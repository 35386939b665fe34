# Google Benchmark targets: built with the project, never part of the test run.
find_package(benchmark REQUIRED)
add_executable(hil_protocol_benchmark protocol_benchmark.cpp)
# hil::bench_perf for its header-only codec workload, the one `hilbench perf` times.
target_link_libraries(hil_protocol_benchmark PRIVATE hil::bench_perf benchmark::benchmark_main)
hil_target_options(hil_protocol_benchmark)
