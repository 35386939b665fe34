#include "run_json.hpp"

#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hil::bench::trace {

namespace {

using Json = nlohmann::ordered_json;
constexpr int kIndent = 1;

Json header_json(const TraceHeader& header) {
  return {{"scenario", header.scenario},
          {"seed", header.seed},
          {"link", header.link_spec},
          {"robot", header.robot},
          {"plant", header.plant},
          {"sample_period_us", header.sample_period_us},
          {"wire_medium", to_string(header.wire_medium)},
          {"wheels", header.wheel_names},
          {"ports", header.ports}};
}

// JSON has no NaN; a figure that could not be measured is null.
Json number_json(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

Json step_json(const StepResult& step) {
  Json figures = Json::array();
  for (const Figure& figure : step.figures) {
    figures.push_back(
        {{"name", figure.name}, {"value", number_json(figure.value)}, {"unit", figure.unit}});
  }
  return {{"name", step.name},         {"termination", step.termination},
          {"start_us", step.start_us}, {"end_us", step.end_us},
          {"passed", step.passed},     {"figures", figures},
          {"message", step.message}};
}

Json fault_json(const FaultEvent& fault) {
  Json parameters = Json::array();
  for (const FaultParameter& parameter : fault.parameters) {
    parameters.push_back({{"name", parameter.name}, {"value", parameter.value}});
  }
  return {{"kind", fault.kind},
          {"start_us", fault.start_us},
          {"end_us", fault.end_us},
          {"parameters", parameters}};
}

// A struct of counters as an object, by its field table (link statistics, corruption audit).
template <class Counters, class Field>
Json counters_json(const Counters& counters, std::span<const Field> fields) {
  Json object = Json::object();
  for (const Field& field : fields) {
    object[field.name] = counters.*field.member;
  }
  return object;
}

template <class Counters, class Field>
Counters parse_counters(const Json& json, std::span<const Field> fields) {
  Counters counters;
  for (const Field& field : fields) {
    counters.*field.member = json.at(field.name).template get<std::uint64_t>();
  }
  return counters;
}

Json verdict_json(const Verdict& verdict) {
  Json json = {{"passed", verdict.passed}, {"failures", verdict.failures}};
  // Only an inconclusive run has the key: every other run.json keeps its bytes.
  if (!verdict.inconclusive.empty()) json["inconclusive"] = verdict.inconclusive;
  return json;
}

TraceHeader parse_header(const Json& json) {
  TraceHeader header;
  header.scenario = json.at("scenario").get<std::string>();
  header.seed = json.at("seed").get<std::uint64_t>();
  header.link_spec = json.at("link").get<std::string>();
  header.robot = json.at("robot").get<std::string>();
  header.plant = json.at("plant").get<std::string>();
  header.sample_period_us = json.at("sample_period_us").get<std::uint64_t>();
  const auto medium = parse_wire_medium(json.at("wire_medium").get<std::string>());
  if (!medium) {
    throw std::invalid_argument("wire_medium must be serial or can");
  }
  header.wire_medium = *medium;
  header.wheel_names = json.at("wheels").get<std::vector<std::string>>();
  header.ports = json.at("ports").get<std::vector<std::uint8_t>>();
  return header;
}

StepResult parse_step(const Json& json) {
  StepResult step;
  step.name = json.at("name").get<std::string>();
  step.termination = json.at("termination").get<std::string>();
  step.start_us = json.at("start_us").get<std::uint64_t>();
  step.end_us = json.at("end_us").get<std::uint64_t>();
  step.passed = json.at("passed").get<bool>();
  for (const Json& figure : json.at("figures")) {
    const Json& value = figure.at("value");
    step.figures.push_back({figure.at("name").get<std::string>(),
                            value.is_null() ? std::numeric_limits<double>::quiet_NaN()
                                            : value.get<double>(),
                            figure.at("unit").get<std::string>()});
  }
  step.message = json.at("message").get<std::string>();
  return step;
}

FaultEvent parse_fault(const Json& json) {
  FaultEvent fault;
  fault.kind = json.at("kind").get<std::string>();
  fault.start_us = json.at("start_us").get<std::uint64_t>();
  fault.end_us = json.at("end_us").get<std::uint64_t>();
  for (const Json& parameter : json.at("parameters")) {
    fault.parameters.push_back(
        {parameter.at("name").get<std::string>(), parameter.at("value").get<std::string>()});
  }
  return fault;
}

Trace parse_trace(const Json& json) {
  if (json.at("format").get<std::string>() != "hilbench-run" ||
      json.at("version").get<int>() != kTraceFormatVersion) {
    throw std::invalid_argument("not a hilbench-run file of version " +
                                std::to_string(kTraceFormatVersion));
  }
  Trace trace;
  trace.header = parse_header(json.at("header"));
  trace.verdict.passed = json.at("verdict").at("passed").get<bool>();
  trace.verdict.failures = json.at("verdict").at("failures").get<std::vector<std::string>>();
  trace.verdict.inconclusive = json.at("verdict").value("inconclusive", std::string());
  for (const Json& step : json.at("steps")) {
    trace.steps.push_back(parse_step(step));
  }
  for (const Json& fault : json.at("faults")) {
    trace.faults.push_back(parse_fault(fault));
  }
  trace.link = parse_counters<LinkStatistics>(json.at("link_statistics"), link_statistic_fields());
  if (const auto audit = json.find("corruption_audit"); audit != json.end()) {
    trace.audit = parse_counters<CorruptionAudit>(*audit, corruption_audit_fields());
  }
  trace.firmware.flags = json.at("firmware_faults").at("flags").get<std::uint32_t>();
  trace.firmware.names = json.at("firmware_faults").at("names").get<std::vector<std::string>>();
  return trace;
}

}  // namespace

std::string render_run_json(const Trace& trace) {
  Json steps = Json::array();
  for (const StepResult& step : trace.steps) {
    steps.push_back(step_json(step));
  }
  Json faults = Json::array();
  for (const FaultEvent& fault : trace.faults) {
    faults.push_back(fault_json(fault));
  }
  Json json = {
      {"format", "hilbench-run"},
      {"version", kTraceFormatVersion},
      {"header", header_json(trace.header)},
      {"verdict", verdict_json(trace.verdict)},
      {"steps", steps},
      {"faults", faults},
      {"link_statistics", counters_json(trace.link, link_statistic_fields())}};
  // Only audited runs have the key, so the run.json of every other run keeps its bytes.
  if (trace.audit) json["corruption_audit"] = counters_json(*trace.audit, corruption_audit_fields());
  json["firmware_faults"] = {{"flags", trace.firmware.flags}, {"names", trace.firmware.names}};
  // Invalid UTF-8 in a message (a garbage-byte fault echoed back) is replaced, not fatal.
  return json.dump(kIndent, ' ', false, Json::error_handler_t::replace) + "\n";
}

Result<Trace> parse_run_json(std::string_view text, std::string_view source_name) {
  try {
    return parse_trace(Json::parse(text));
  } catch (const std::exception& error) {
    return Error{ErrorCode::kBadFile, std::string(source_name) + ": " + error.what() +
                                          "; run.json is written by hilbench, re-record the "
                                          "trace rather than editing it"};
  }
}

}  // namespace hil::bench::trace
