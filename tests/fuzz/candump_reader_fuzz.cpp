// Arbitrary text into the one candump -L reader (hil/protocol/candump.hpp). It reports errors as
// values, so nothing may be thrown at all; an error names the source and line first. Every
// record it returns is a frame the protocol can carry, and formatting it and parsing the line
// back gives the same record (the recorder and the reader share one format).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "fuzz_check.hpp"
#include "hil/protocol/candump.hpp"

namespace {

using namespace hil::protocol::text;

constexpr std::string_view kSource = "fuzz.log";

void check_record(const CandumpRecord& record) {
  HIL_FUZZ_CHECK(record.frame.id <= hil::protocol::kCanMaxStandardId, "record with an extended identifier");
  HIL_FUZZ_CHECK(record.frame.len <= hil::protocol::kCanMaxDataBytes, "record longer than 8 bytes");
  HIL_FUZZ_CHECK(!record.interface.empty(), "record without an interface");
  const std::string line = format_candump_line(record);
  const Result<CandumpRecord> again = parse_candump_line(line);
  HIL_FUZZ_CHECK(again.ok(), "a formatted record does not parse back");
  HIL_FUZZ_CHECK(again.value().timestamp == record.timestamp && again.value().interface == record.interface &&
                     again.value().frame.id == record.frame.id && again.value().frame.len == record.frame.len &&
                     std::memcmp(again.value().frame.data, record.frame.data, record.frame.len) == 0,
                 "a formatted record parses back to another record");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const Result<std::vector<CandumpLogLine>> log = read_candump_log(text, kSource);
  if (!log.ok()) {
    HIL_FUZZ_CHECK(std::string_view(log.error()).starts_with(std::string(kSource) + ":"),
                   "a log error that does not name the source line");
    return 0;
  }
  for (const CandumpLogLine& line : log.value()) {
    check_record(line.record);
  }
  return 0;
}
