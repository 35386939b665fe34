# The trace of one run and its files: the model, samples.csv and its columns, run.json, the wire
# logs (serial and candump -L), manifest and trace hash, fixture recordings, validation, the
# pcapng capture of the wire.
add_library(hil_bench_trace STATIC
  src/candump_codec.cpp
  src/candump_wire_log.cpp
  src/file_io.cpp
  src/fixture_recording.cpp
  src/number_text.cpp
  src/recording.cpp
  src/run_json.cpp
  src/sample_columns.cpp
  src/samples_csv.cpp
  src/serial_wire_log.cpp
  src/text_lines.cpp
  src/trace.cpp
  src/trace_files.cpp
  src/trace_hash.cpp
  src/validate.cpp
  src/wire_pcapng.cpp
)
add_library(hil::bench_trace ALIAS hil_bench_trace)
hil_bench_part(hil_bench_trace
  PUBLIC hil::transport
  PRIVATE hil::protocol hil::protocol_text nlohmann_json::nlohmann_json)
