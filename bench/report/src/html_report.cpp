#include "hil/bench/report/html.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "hil/bench/trace/file_io.hpp"
#include "hil/bench/report/console.hpp"
#include "hil/bench/trace/number_text.hpp"
#include "hil/bench/trace/trace_hash.hpp"
#include "html_style.hpp"
#include "markup.hpp"
#include "svg_chart.hpp"

namespace hil::bench::report {

namespace {

using trace::Sample;
using trace::Trace;

constexpr double kMicrosPerSecond = 1e6;
constexpr double kMillisPerSecond = 1e3;
constexpr int kTimeDecimals = 3;
constexpr int kFigureDecimals = 4;
constexpr int kWallDecimals = 2;
// Distinguishable on white and for the common colour-vision deficiencies (Tableau 10).
constexpr std::array<const char*, 8> kPalette{"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                              "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
constexpr const char* kTruthColour = "#1f77b4";
constexpr const char* kOdometryColour = "#ff7f0e";
constexpr const char* kPlanColour = "#2ca02c";

double seconds(std::uint64_t time_us) { return static_cast<double>(time_us) / kMicrosPerSecond; }
std::string seconds_text(std::uint64_t time_us) {
  return trace::format_fixed(seconds(time_us), kTimeDecimals);
}
const char* palette(std::size_t i) { return kPalette.at(i % kPalette.size()); }

std::string cell(const std::string& text, const char* css_class = nullptr) {
  return css_class == nullptr ? "<td>" + escape_text(text) + "</td>"
                              : "<td class=\"" + std::string(css_class) + "\">" +
                                    escape_text(text) + "</td>";
}

std::string result_cell(bool passed) { return cell(passed ? "PASS" : "FAIL", passed ? "pass" : "fail"); }

std::string header_row(std::initializer_list<const char*> names) {
  std::string row = "<tr>";
  for (const char* name : names) {
    row += "<th>" + std::string(name) + "</th>";
  }
  return row + "</tr>\n";
}

template <typename Extract>
std::vector<ChartPoint> series_points(const std::vector<Sample>& samples, Extract extract) {
  std::vector<ChartPoint> points;
  points.reserve(samples.size());
  for (const Sample& sample : samples) {
    points.push_back(extract(sample));
  }
  return points;
}

PathChart path_chart(const Trace& trace) {
  PathChart chart{"plot-xy", "XY path in the world frame (arrows: truth heading at start and end)",
                  {}, {}};
  const auto pose_series = [&](const char* label, const char* colour, const char* dash,
                               trace::PoseWorld Sample::*pose) {
    chart.series.push_back({label, colour, dash, series_points(trace.samples, [&](const Sample& s) {
                              return ChartPoint{(s.*pose).x_m, (s.*pose).y_m};
                            })});
  };
  pose_series("ground truth (physics)", kTruthColour, "", &Sample::truth_world);
  pose_series("odometry (stack)", kOdometryColour, "7 4", &Sample::odometry_world);
  pose_series("plan (setpoint)", kPlanColour, "2 4", &Sample::plan_world);
  if (!trace.samples.empty()) {
    for (const Sample* sample : {&trace.samples.front(), &trace.samples.back()}) {
      const trace::PoseWorld& pose = sample->truth_world;
      chart.arrows.push_back({pose.x_m, pose.y_m, pose.heading_rad, kTruthColour});
    }
  }
  return chart;
}

TimeChart time_chart_frame(const Trace& trace, std::string id, std::string title,
                           std::string y_label) {
  TimeChart chart{std::move(id), std::move(title), std::move(y_label), 0.0, {}, {}, {}};
  chart.t_end_s = trace.samples.empty() ? 0.0 : seconds(trace.samples.back().time_us);
  for (const trace::FaultEvent& fault : trace.faults) {
    chart.shaded.push_back({seconds(fault.start_us), seconds(fault.end_us), fault.kind});
    chart.t_end_s = std::max(chart.t_end_s, seconds(fault.end_us));
  }
  for (std::size_t i = 0; i < trace.steps.size(); ++i) {
    chart.markers.push_back({seconds(trace.steps[i].start_us), std::to_string(i + 1)});
    chart.t_end_s = std::max(chart.t_end_s, seconds(trace.steps[i].end_us));
  }
  return chart;
}

TimeChart wheel_chart(const Trace& trace) {
  TimeChart chart = time_chart_frame(trace, "plot-wheels", "Wheel speeds (physical wheels, from the physics)",
                                     "angular speed (rad/s)");
  for (std::size_t wheel = 0; wheel < trace.header.wheel_names.size(); ++wheel) {
    chart.series.push_back({trace.header.wheel_names[wheel], palette(wheel), "",
                            series_points(trace.samples, [&](const Sample& s) {
                              return ChartPoint{seconds(s.time_us), s.wheel_speed_rad_s.at(wheel)};
                            })});
  }
  return chart;
}

// "port 2 (velocity)", or every mode the port went through in order of first use.
std::string port_label(const Trace& trace, std::size_t port) {
  std::vector<trace::PortMode> modes;
  for (const Sample& sample : trace.samples) {
    const trace::PortMode mode = sample.ports.at(port).mode;
    if (std::find(modes.begin(), modes.end(), mode) == modes.end()) {
      modes.push_back(mode);
    }
  }
  std::string label = "port " + std::to_string(trace.header.ports.at(port)) + " (";
  for (std::size_t i = 0; i < modes.size(); ++i) {
    label += (i == 0 ? "" : "/") + std::string(to_string(modes[i]));
  }
  return label + ")";
}

TimeChart port_chart(const Trace& trace, std::string id, std::string title, std::string y_label,
                     double trace::PortSample::*field) {
  TimeChart chart = time_chart_frame(trace, std::move(id), std::move(title), std::move(y_label));
  for (std::size_t port = 0; port < trace.header.ports.size(); ++port) {
    chart.series.push_back({port_label(trace, port), palette(port), "",
                            series_points(trace.samples, [&](const Sample& s) {
                              return ChartPoint{seconds(s.time_us), s.ports.at(port).*field};
                            })});
  }
  return chart;
}

std::string facts_table(const RunRecord& record) {
  const Trace& trace = record.trace;
  const RunSummary summary = summarize(record);
  std::vector<std::pair<const char*, std::string>> rows{
      {"scenario", trace.header.scenario},
      {"seed", std::to_string(trace.header.seed)},
      {"link", trace.header.link_spec + " (" + to_string(trace.header.wire_medium) + ")"},
      {"robot", trace.header.robot},
      {"plant", trace.header.plant},
      {"sample period", trace::format_fixed(seconds(trace.header.sample_period_us) * kMillisPerSecond, kTimeDecimals) + " ms"},
      {"simulated time", seconds_text(summary.simulated_us) + " s"},
      {"wall time", trace::format_fixed(record.wall_time_s, kWallDecimals) + " s"},
      {"samples / wire events", std::to_string(trace.samples.size()) + " / " +
                                    std::to_string(trace.wire_events.size())}};
  if (record.trace_hash) {
    rows.emplace_back("trace hash", trace::format_hash(*record.trace_hash));
  }
  std::string html = "<table class=\"facts\">\n";
  for (const auto& [name, value] : rows) {
    html += "<tr><th>" + std::string(name) + "</th>" + cell(value) + "</tr>\n";
  }
  return html + "</table>\n";
}

const char* css_class(const RunSummary& run) {
  if (!run.inconclusive.empty()) return "inconclusive";
  return run.passed ? "pass" : "fail";
}

std::string failures_list(const Trace& trace) {
  std::string html;
  if (!trace.verdict.inconclusive.empty()) {
    html = "<div class=\"failures\"><strong>Inconclusive</strong><p>" +
           escape_text(trace.verdict.inconclusive) + "</p></div>\n";
  }
  if (trace.verdict.failures.empty()) {
    return html;
  }
  html += std::string("<div class=\"failures\"><strong>") +
          (trace.verdict.inconclusive.empty()
               ? "Failed expectations"
               : "What the expectations said (no verdict: the run was inconclusive)") +
          "</strong><ul>\n";
  for (const std::string& failure : trace.verdict.failures) {
    html += "<li>" + escape_text(failure) + "</li>\n";
  }
  return html + "</ul></div>\n";
}

std::string figures_text(const trace::StepResult& step) {
  std::string text;
  for (const trace::Figure& figure : step.figures) {
    text += (text.empty() ? "" : "; ") + figure.name + " " +
            trace::format_fixed(figure.value, kFigureDecimals) +
            (figure.unit.empty() ? "" : " " + figure.unit);
  }
  return text;
}

std::string steps_table(const Trace& trace) {
  if (trace.steps.empty()) {
    return "<p class=\"none\">no steps ran</p>\n";
  }
  std::string html = "<table>\n" + header_row({"#", "step", "termination", "start (s)", "end (s)",
                                               "result", "figures", "message"});
  for (std::size_t i = 0; i < trace.steps.size(); ++i) {
    const trace::StepResult& step = trace.steps[i];
    html += "<tr>" + cell(std::to_string(i + 1), "num") + "<td><code>" + escape_text(step.name) +
            "</code></td>" + cell(step.termination) + cell(seconds_text(step.start_us), "num") +
            cell(seconds_text(step.end_us), "num") + result_cell(step.passed) +
            cell(figures_text(step)) + cell(step.message) + "</tr>\n";
  }
  return html + "</table>\n";
}

std::string faults_table(const Trace& trace) {
  if (trace.faults.empty()) {
    return "<p class=\"none\">no faults injected</p>\n";
  }
  std::string html = "<table>\n" + header_row({"fault", "start (s)", "end (s)", "parameters"});
  for (const trace::FaultEvent& fault : trace.faults) {
    std::string parameters;
    for (const trace::FaultParameter& parameter : fault.parameters) {
      parameters += (parameters.empty() ? "" : ", ") + parameter.name + "=" + parameter.value;
    }
    html += "<tr>" + cell(fault.kind) + cell(seconds_text(fault.start_us), "num") +
            cell(seconds_text(fault.end_us), "num") + cell(parameters) + "</tr>\n";
  }
  return html + "</table>\n";
}

std::string link_table(const Trace& trace) {
  std::string html = "<table>\n" + header_row({"counter", "value"});
  for (const trace::LinkStatisticField& field : trace::link_statistic_fields()) {
    html += "<tr>" + cell(field.name) + cell(std::to_string(trace.link.*field.member), "num") +
            "</tr>\n";
  }
  return html + "</table>\n";
}

std::string audit_table(const Trace& trace) {
  if (!trace.audit) {
    return "<p class=\"none\">not audited (only in-process runs with link faults are)</p>\n";
  }
  std::string html = "<table>\n" + header_row({"host to firmware", "count"});
  for (const trace::CorruptionAuditField& field : trace::corruption_audit_fields()) {
    html += "<tr>" + cell(field.words) + cell(std::to_string(*trace.audit.*field.member), "num") +
            "</tr>\n";
  }
  return html + "</table>\n";
}

std::string firmware_text(const Trace& trace) {
  if (trace.firmware.names.empty() && trace.firmware.flags == 0) {
    return "<p class=\"none\">no fault flags raised</p>\n";
  }
  std::string names;
  for (const std::string& name : trace.firmware.names) {
    names += (names.empty() ? "" : ", ") + name;
  }
  return "<p>" + escape_text(names) + " (flags " + std::to_string(trace.firmware.flags) +
         ")</p>\n";
}

std::string back_to_index(const std::string& page_path) {
  std::string prefix;
  for (const char c : page_path) {
    prefix += c == '/' ? "../" : "";
  }
  return "<p class=\"nav\"><a href=\"" + prefix + kIndexPageName + "\">&larr; all runs</a></p>\n";
}

}  // namespace

std::string render_run_page(const RunRecord& record) {
  const Trace& trace = record.trace;
  const RunSummary summary = summarize(record);
  const std::string result = result_word(summary);
  std::string body = back_to_index(run_page_path(trace.header, record.several_seeds));
  body += "<h1><span class=\"badge " + std::string(css_class(summary)) + "\">" + result +
          "</span>" + escape_text(run_label(trace.header, record.several_seeds)) + "</h1>\n";
  body += facts_table(record) + failures_list(trace);
  body += "<h2>Steps</h2>\n" + steps_table(trace);
  body += "<h2>Path</h2>\n" + render_path_chart(path_chart(trace));
  body += "<h2>Wheels and commands</h2>\n" + render_time_chart(wheel_chart(trace));
  body += render_time_chart(port_chart(trace, "plot-commands", "Commands on the wire, per firmware port",
                                       "target (wire unit of the mode)",
                                       &trace::PortSample::target));
  body += render_time_chart(port_chart(trace, "plot-bemf", "BEMF readback, per firmware port",
                                       "BEMF (counts)", &trace::PortSample::bemf_counts));
  body += "<h2>Faults</h2>\n" + faults_table(trace);
  body += "<h2>Link statistics</h2>\n" + link_table(trace);
  body += "<h2>Corruption audit</h2>\n" + audit_table(trace);
  body += "<h2>Firmware fault flags</h2>\n" + firmware_text(trace);
  return html_page(result + " " + run_label(trace.header, record.several_seeds) +
                       " - hilbench",
                   body);
}

std::string render_index_page(std::span<const RunSummary> runs) {
  std::string body = "<h1>hilbench runs</h1>\n<p><strong>" + escape_text(closing_line(runs)) +
                     "</strong></p>\n<table>\n" +
                     header_row({"result", "run", "steps", "simulated (s)", "wall (s)",
                                 "first failure"});
  for (const RunSummary& run : runs) {
    body += "<tr>" + cell(result_word(run), css_class(run)) + "<td><a href=\"" + escape_attribute(run.page) +
            "\">" + escape_text(run.label) + "</a></td>" +
            cell(std::to_string(count_passed_steps(run)) + "/" + std::to_string(run.steps.size()), "num") +
            cell(seconds_text(run.simulated_us), "num") +
            cell(trace::format_fixed(run.wall_time_s, kWallDecimals), "num") +
            cell(first_reason(run)) + "</tr>\n";
  }
  return html_page("hilbench runs", body + "</table>\n");
}

trace::Result<RunSummary> write_run_page(const std::filesystem::path& report_dir,
                                         const RunRecord& record) {
  RunSummary summary = summarize(record);
  const std::filesystem::path path = report_dir / summary.page;
  if (auto created = trace::make_directories(path.parent_path()); !created) {
    return created.error();
  }
  if (auto written = trace::write_whole_file(path, render_run_page(record)); !written) {
    return written.error();
  }
  return summary;
}

trace::Status write_index_page(const std::filesystem::path& report_dir,
                               std::span<const RunSummary> runs) {
  if (auto created = trace::make_directories(report_dir); !created) {
    return created;
  }
  return trace::write_whole_file(report_dir / kIndexPageName, render_index_page(runs));
}

}  // namespace hil::bench::report
