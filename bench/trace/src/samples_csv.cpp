#include "hil/bench/trace/samples_csv.hpp"

#include <cstddef>

#include "hil/bench/trace/sample_columns.hpp"
#include "text_lines.hpp"

namespace hil::bench::trace {

namespace {

std::string header_line(const std::vector<SampleColumn>& columns) {
  std::string line;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    line += (i == 0 ? "" : ",") + columns[i].name;
  }
  return line;
}

constexpr std::string_view kWhatToDo =
    "samples.csv is written by hilbench, re-record the trace rather than editing it";

}  // namespace

std::string render_samples_csv(const TraceHeader& header, const std::vector<Sample>& samples) {
  const std::vector<SampleColumn> columns = sample_columns(header);
  std::string text = header_line(columns) + "\n";
  for (const Sample& sample : samples) {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (i > 0) {
        text += ',';
      }
      text += column_text(columns[i], sample);
    }
    text += '\n';
  }
  return text;
}

Result<std::vector<Sample>> parse_samples_csv(std::string_view text, const TraceHeader& header,
                                              std::string_view source_name) {
  const std::vector<SampleColumn> columns = sample_columns(header);
  const std::vector<std::string_view> lines = split_lines(text);
  const std::string expected_header = header_line(columns);
  if (lines.empty() || lines.front() != expected_header) {
    return bad_line(source_name, 1,
                    "the column line does not match the trace header; expected " +
                        quoted(expected_header),
                    kWhatToDo);
  }
  std::vector<Sample> samples;
  samples.reserve(lines.size() - 1);
  for (std::size_t row = 1; row < lines.size(); ++row) {
    const std::vector<std::string_view> fields = split_fields(lines[row], ',');
    if (fields.size() != columns.size()) {
      return bad_line(source_name, row + 1,
                      std::to_string(fields.size()) + " fields, expected " +
                          std::to_string(columns.size()),
                      kWhatToDo);
    }
    Sample sample;
    sample.wheel_speed_rad_s = std::vector<double>(header.wheel_names.size(), 0.0);
    sample.ports = std::vector<PortSample>(header.ports.size());
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (!parse_column_text(columns[i], fields[i], sample)) {
        return bad_line(source_name, row + 1,
                        "column " + columns[i].name + ": " + quoted(fields[i]) +
                            " is not a valid value",
                        kWhatToDo);
      }
    }
    samples.push_back(std::move(sample));
  }
  return samples;
}

}  // namespace hil::bench::trace
