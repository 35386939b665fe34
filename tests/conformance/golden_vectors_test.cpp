// The checked-in golden vectors are the wire contract: every one must hold in both directions
// (logical -> serial bytes and CAN frame, and back), every message must have one, and the
// vectors, SPEC tables and Wireshark dissector must be exactly what the message table generates
// today.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "hil/protocol/crc32c.hpp"
#include "hil/protocol/golden.hpp"
#include "hil/protocol/wireshark_dissector.hpp"

namespace hil::protocol::text {
namespace {

const std::string kRoot = HIL_SOURCE_DIR;

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

std::vector<GoldenVector> checked_in_vectors() {
  const auto vectors = load_vector_dir(kRoot + "/" + std::string(kVectorDir));
  EXPECT_TRUE(vectors.ok()) << vectors.error();
  return vectors.ok() ? vectors.value() : std::vector<GoldenVector>{};
}

TEST(GoldenVectors, EveryVectorHoldsInBothDirections) {
  const std::vector<GoldenVector> vectors = checked_in_vectors();
  ASSERT_FALSE(vectors.empty());
  for (const GoldenVector& vector : vectors) {
    const Verdict verdict = verify(vector);
    EXPECT_TRUE(verdict.passed) << verdict.detail;
  }
}

TEST(GoldenVectors, EveryMessageHasAtLeastOneVector) {
  std::set<std::string> covered;
  for (const GoldenVector& vector : checked_in_vectors()) {
    const auto logical = parse_logical(vector.logical);
    ASSERT_TRUE(logical.ok()) << vector.origin << ": " << logical.error();
    covered.insert(std::string(logical.value().message->name));
  }
  for (const MessageDescriptor& message : messages()) {
    EXPECT_EQ(covered.count(std::string(message.name)), 1U) << message.name << " has no golden vector";
  }
}

TEST(GoldenVectors, ATamperedVectorFailsVerification) {
  std::vector<GoldenVector> vectors = checked_in_vectors();
  ASSERT_FALSE(vectors.empty());
  GoldenVector tampered = vectors.front();
  tampered.serial_hex[6] = tampered.serial_hex[6] == '0' ? '1' : '0';
  EXPECT_FALSE(verify(tampered).passed);
  GoldenVector wrong_counter = vectors.front();
  wrong_counter.counter = (wrong_counter.counter + 1U) % 256U;
  EXPECT_FALSE(verify(wrong_counter).passed);
}

TEST(Generated, VectorFilesMatchTheMessageTable) {
  for (const MessageDescriptor& message : messages()) {
    const std::string path = kRoot + "/" + std::string(kVectorDir) + "/" + vector_file_name(message);
    EXPECT_EQ(read(path), render_vector_file(message))
        << path << " is out of date with message_table.def; regenerate with: " << kRegenerateCommand;
  }
}

TEST(Generated, SpecTablesMatchTheMessageTable) {
  const std::string spec = read(kRoot + "/" + std::string(kSpecPath));
  const auto expected = splice_generated(spec, render_spec_tables());
  ASSERT_TRUE(expected.ok()) << expected.error();
  EXPECT_TRUE(expected.value() == spec)
      << kSpecPath << " tables are out of date with message_table.def; regenerate with: " << kRegenerateCommand;
}

TEST(Generated, WiresharkDissectorMatchesTheMessageTable) {
  const std::string path = kRoot + "/" + std::string(kDissectorPath);
  EXPECT_TRUE(read(path) == render_wireshark_dissector())
      << path << " is out of date with message_table.def; regenerate with: " << kRegenerateCommand;
}

TEST(Generated, SpecStatesTheCrcCheckValueTheImplementationComputes) {
  const std::uint8_t input[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  char computed[16];
  std::snprintf(computed, sizeof computed, "0x%08X", static_cast<unsigned>(crc32c(input)));
  const std::string spec = read(kRoot + "/" + std::string(kSpecPath));
  const std::string line = "CRC check value of ASCII \"123456789\" (computed by the implementation) | `" +
                           std::string(computed) + "`";
  EXPECT_NE(spec.find(line), std::string::npos) << "SPEC.md must state check value " << computed;
  EXPECT_STREQ(computed, "0xE3069283");  // the published CRC-32C check value
}

}  // namespace
}  // namespace hil::protocol::text
