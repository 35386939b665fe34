#pragma once
// samples.csv: one header line with the column names of sample_columns(), then one line per
// sample, comma separated, '\n' line ends, no quoting (no field can contain a comma).
#include <string>
#include <string_view>
#include <vector>

#include "hil/bench/trace/result.hpp"
#include "hil/bench/trace/trace.hpp"

namespace hil::bench::trace {

// The samples must be consistent with the header (validate_trace).
[[nodiscard]] std::string render_samples_csv(const TraceHeader& header,
                                             const std::vector<Sample>& samples);

// Reads what render_samples_csv wrote for this header; errors name `source_name:line`.
[[nodiscard]] Result<std::vector<Sample>> parse_samples_csv(std::string_view text,
                                                            const TraceHeader& header,
                                                            std::string_view source_name);

}  // namespace hil::bench::trace
