# One run of a scenario with what it leaves behind (trace directory and hash, pcapng capture,
# HTML page, summary), shared by `hilbench run` and the Python package.
add_library(hil_bench_job STATIC
  src/job.cpp
)
add_library(hil::bench_job ALIAS hil_bench_job)
hil_bench_part(hil_bench_job
  PUBLIC hil::bench_scenario hil::bench_report hil::transport
  PRIVATE hil::bench_trace)
