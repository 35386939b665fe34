#pragma once
// `--junit FILE`: the runs as JUnit XML, the format CI servers (GitLab, Jenkins, GitHub actions
// reporters) read. One testsuite "hilbench"; one testcase per run, classname the scenario's
// folder with '.' for '/', name the rest (plus the seed when several seeds run); a failed run has
// one <failure> whose message is the first failed expectation and whose text lists all of them;
// <system-out> lists the steps.
#include <filesystem>
#include <span>
#include <string>

#include "hil/bench/report/run_record.hpp"
#include "hil/bench/trace/result.hpp"

namespace hil::bench::report {

[[nodiscard]] std::string render_junit_xml(std::span<const RunSummary> runs);
[[nodiscard]] trace::Status write_junit_file(const std::filesystem::path& path,
                                             std::span<const RunSummary> runs);

}  // namespace hil::bench::report
