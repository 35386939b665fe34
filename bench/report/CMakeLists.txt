# What a person reads after a run: the console summary, the HTML report with its SVG plots, the
# JUnit file, from run records over traces.
add_library(hil_bench_report STATIC
  src/console.cpp
  src/html_report.cpp
  src/html_style.cpp
  src/junit.cpp
  src/markup.cpp
  src/run_record.cpp
  src/svg_chart.cpp
)
add_library(hil::bench_report ALIAS hil_bench_report)
hil_bench_part(hil_bench_report
  PUBLIC hil::bench_trace)
