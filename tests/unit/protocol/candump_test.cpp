// The one candump -L codec (hil/protocol/candump.hpp): the lines can-utils writes read back, the
// lines it writes are the ones candump writes, and what the protocol cannot carry is an error
// that says so, naming file and line in a log.
#include "hil/protocol/candump.hpp"

#include <gtest/gtest.h>

#include <initializer_list>

namespace hil::protocol::text {
namespace {

CandumpRecord record(std::int64_t micros, const char* interface, std::uint16_t id,
                     std::initializer_list<std::uint8_t> bytes) {
  CandumpRecord r;
  r.timestamp = std::chrono::microseconds{micros};
  r.interface = interface;
  r.frame.id = id;
  r.frame.len = static_cast<std::uint8_t>(bytes.size());
  std::copy(bytes.begin(), bytes.end(), r.frame.data);
  return r;
}

void expect_same(const CandumpRecord& got, const CandumpRecord& want) {
  EXPECT_EQ(got.timestamp, want.timestamp);
  EXPECT_EQ(got.interface, want.interface);
  EXPECT_EQ(got.frame.id, want.frame.id);
  ASSERT_EQ(got.frame.len, want.frame.len);
  for (std::size_t i = 0; i < got.frame.len; ++i) EXPECT_EQ(got.frame.data[i], want.frame.data[i]);
}

TEST(Candump, ParsesTheCanUtilsExample) {
  auto parsed = parse_candump_line("(1436509052.249713) vcan0 123#DEADBEEF");
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  expect_same(parsed.value(), record(1'436'509'052'249'713, "vcan0", 0x123, {0xDE, 0xAD, 0xBE, 0xEF}));
}

TEST(Candump, FormatsExactlyAsCandumpDoes) {
  // candump prints "%03X" identifiers, upper-case data and six-digit microseconds.
  EXPECT_EQ(format_candump_line(record(1'700'000'123'000'042, "can0", 0x07, {0x0a, 0x00})),
            "(1700000123.000042) can0 007#0A00");
  EXPECT_EQ(format_candump_line(record(5'000'001, "vcan0", 0x7FF, {})), "(5.000001) vcan0 7FF#");
  EXPECT_EQ(format_candump_line(record(0, "can0", 0x091, {0x01, 0x06, 0xFF, 0x09})), "(0.000000) can0 091#0106FF09");
}

TEST(Candump, AFrameAloneIsCansendsForm) {
  const auto frame = parse_candump_frame("091#0106ff09");
  ASSERT_TRUE(frame.ok()) << frame.error();
  EXPECT_EQ(format_candump_frame(frame.value()), "091#0106FF09");
  const auto line = parse_candump_frame("(0.000000) can0 091#00");
  ASSERT_FALSE(line.ok());
  EXPECT_NE(line.error().find("expected a frame like '123#DEADBEEF'"), std::string::npos) << line.error();
}

TEST(Candump, WrittenLinesReadBackIdentically) {
  const std::vector<CandumpRecord> written = {
      record(1'700'000'000'000'001, "vcan0", 0x000, {}),
      record(1'700'000'000'500'000, "vcan0", 0x7FF, {1, 2, 3, 4, 5, 6, 7, 8}),
      record(1'700'000'001'999'999, "can1", 0x2A5, {0xFF}),
  };
  std::string log;
  for (const auto& r : written) log += format_candump_line(r) + "\n";
  auto read = read_candump_log(log, "roundtrip.log");
  ASSERT_TRUE(read.ok()) << read.error();
  ASSERT_EQ(read.value().size(), written.size());
  for (std::size_t i = 0; i < written.size(); ++i) {
    expect_same(read.value()[i].record, written[i]);
    EXPECT_EQ(read.value()[i].line_number, i + 1);
  }
}

TEST(Candump, AcceptsLowerCaseHexCrLfBlankLinesAndTheDirectionMark) {
  auto read = read_candump_log("(1.000000) vcan0 1ab#beef\r\n\n(2.000000)\tvcan0 1AB# R\n(3.000000) vcan0 001#00 T",
                               "windows.log");
  ASSERT_TRUE(read.ok()) << read.error();
  ASSERT_EQ(read.value().size(), 3U);
  expect_same(read.value()[0].record, record(1'000'000, "vcan0", 0x1AB, {0xBE, 0xEF}));
  EXPECT_EQ(read.value()[1].line_number, 3U) << "blank lines count";
  expect_same(read.value()[2].record, record(3'000'000, "vcan0", 0x001, {0x00}));
}

TEST(Candump, LogErrorsNameFileAndLine) {
  auto read = read_candump_log("(1.000000) vcan0 123#00\n(2.000000) vcan0 12345678#00\n", "bench.log");
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().rfind("bench.log:2: ", 0), 0U) << read.error();
  EXPECT_NE(read.error().find("29-bit"), std::string::npos) << read.error();
}

TEST(Candump, RejectsATimestampTooLargeForMicroseconds) {
  // 9.2e12 s is past what a signed 64-bit microsecond count holds: an error, not an overflow.
  auto read = read_candump_log("(92233720368540.000000) can0 111#0000\n", "huge.log");
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().find("out of range"), std::string::npos) << read.error();
}

TEST(Candump, RejectsWhatTheProtocolCannotCarry) {
  const std::pair<const char*, const char*> cases[] = {
      {"(1.000000) vcan0 123#R", "remote frame"},
      {"(1.000000) vcan0 123##1DEAD", "CAN FD"},
      {"(1.000000) vcan0 800#00", "11-bit"},
      {"(1.000000) vcan0 12#00", "three hex digits"},
      {"(1.000000) vcan0 -12#00", "not hexadecimal"},
      {"(1.000000) vcan0 123#000102030405060708", "0 to 8 bytes"},
      {"(1.000000) vcan0 123#ABC", "0 to 8 bytes"},
      {"(1.000000) vcan0 123#GG", "not hexadecimal"},
      {"(1.000000) vcan0 123#+1", "not hexadecimal"},
      {"(1.0) vcan0 123#00", "six digits after the point"},
      {"1.000000 vcan0 123#00", "parentheses"},
      {"(1.000000) vcan0", "fewer than 3 fields"},
      {"(1.000000) vcan0 123#00 junk", "unexpected 'junk'"},
      {"(1.000000) vcan0 12300", "no '#'"},
  };
  for (const auto& [line, says] : cases) {
    auto parsed = parse_candump_line(line);
    ASSERT_FALSE(parsed.ok()) << line;
    EXPECT_NE(parsed.error().find(says), std::string::npos) << line << " -> " << parsed.error();
    EXPECT_NE(parsed.error().find("expected a candump -L line like"), std::string::npos) << parsed.error();
  }
}

}  // namespace
}  // namespace hil::protocol::text
