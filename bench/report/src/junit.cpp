#include "hil/bench/report/junit.hpp"

#include <algorithm>

#include "hil/bench/trace/file_io.hpp"
#include "hil/bench/trace/number_text.hpp"
#include "markup.hpp"

namespace hil::bench::report {

namespace {

constexpr double kMicrosPerSecond = 1e6;
constexpr int kTimeDecimals = 3;

std::string seconds(double value_s) { return trace::format_fixed(value_s, kTimeDecimals); }

std::string classname(const RunSummary& run) {
  const std::size_t slash = run.scenario.rfind('/');
  if (slash == std::string::npos) {
    return "hilbench";
  }
  std::string name = run.scenario.substr(0, slash);
  std::replace(name.begin(), name.end(), '/', '.');
  return name;
}

std::string case_name(const RunSummary& run) {
  const std::size_t slash = run.scenario.rfind('/');
  const std::string base =
      slash == std::string::npos ? run.scenario : run.scenario.substr(slash + 1);
  return base + run.label.substr(run.scenario.size());
}

std::string step_lines(const RunSummary& run) {
  std::string text = "seed " + std::to_string(run.seed) + ", link " + run.link_spec + ", " +
                     seconds(static_cast<double>(run.simulated_us) / kMicrosPerSecond) +
                     " s simulated\n";
  for (std::size_t i = 0; i < run.steps.size(); ++i) {
    const trace::StepResult& step = run.steps[i];
    text += std::to_string(i + 1) + ". " + (step.passed ? "PASS " : "FAIL ") + step.name + ": " +
            step.termination + " at " +
            seconds(static_cast<double>(step.end_us) / kMicrosPerSecond) + " s";
    text += step.message.empty() ? "\n" : " (" + step.message + ")\n";
  }
  return text;
}

std::string testcase(const RunSummary& run) {
  std::string xml = "    <testcase classname=\"" + escape_attribute(classname(run)) +
                    "\" name=\"" + escape_attribute(case_name(run)) + "\" time=\"" +
                    seconds(run.wall_time_s) + "\">\n";
  if (!run.inconclusive.empty()) {
    // Not a verdict on the robot: JUnit's "skipped", with the reason.
    xml += "      <skipped message=\"" + escape_attribute(run.inconclusive) + "\"/>\n";
  } else if (!run.passed) {
    const std::string message = run.failures.empty() ? "failed" : run.failures.front();
    std::string all;
    for (const std::string& failure : run.failures) {
      all += failure + "\n";
    }
    xml += "      <failure message=\"" + escape_attribute(message) + "\" type=\"expectation\">" +
           escape_text(all) + "</failure>\n";
  }
  xml += "      <system-out>" + escape_text(step_lines(run)) + "</system-out>\n";
  return xml + "    </testcase>\n";
}

}  // namespace

std::string render_junit_xml(std::span<const RunSummary> runs) {
  double total_s = 0.0;
  for (const RunSummary& run : runs) {
    total_s += run.wall_time_s;
  }
  const std::string counts = "tests=\"" + std::to_string(runs.size()) + "\" failures=\"" +
                             std::to_string(count_failed(runs)) + "\" errors=\"0\" skipped=\"" +
                             std::to_string(count_inconclusive(runs)) + "\" time=\"" +
                             seconds(total_s) + "\"";
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += "<testsuites name=\"hilbench\" " + counts + ">\n";
  xml += "  <testsuite name=\"hilbench\" " + counts + ">\n";
  for (const RunSummary& run : runs) {
    xml += testcase(run);
  }
  return xml + "  </testsuite>\n</testsuites>\n";
}

trace::Status write_junit_file(const std::filesystem::path& path,
                               std::span<const RunSummary> runs) {
  if (path.has_parent_path()) {
    if (auto created = trace::make_directories(path.parent_path()); !created) {
      return created;
    }
  }
  return trace::write_whole_file(path, render_junit_xml(runs));
}

}  // namespace hil::bench::report
