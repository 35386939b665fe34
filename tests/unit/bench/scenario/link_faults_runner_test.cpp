// The scenario runner with link and firmware faults on the in-process link: the fault channels
// act on the direction they are given, what they do shows in the trace's link statistics, a
// silence longer than the link timeouts ends the step `link lost` and the firmware's watchdog
// flag is seen once the link is back, and faulty runs stay deterministic for a seed.
#include <gtest/gtest.h>

#include <string>

#include "hil/bench/scenario/runner.hpp"
#include "hil/protocol/messages.hpp"
#include "scenario_text.hpp"

namespace hil::bench::scenario {
namespace {

// A 30 cm forward drive of the correct mecanum robot with the given fault timeline and
// whole-run expectations.
Scenario forward_with(const std::string& faults, const std::string& expect = "") {
  const std::string text = R"(format: 1
description: forward drive under faults
robot: ../../robots/mecanum.yaml
plant: ../../plants/mecanum.yaml
map: ../../maps/open_floor.yaml
max_duration: 10 s
faults:
)" + faults + R"(
mission:
  - drive_forward: {distance: 30 cm, speed: 0.6}
)" + (expect.empty() ? "" : "expect:\n" + expect + "\n");
  return test::parse(text).scenario;
}

trace::Trace run(const Scenario& scenario, std::uint64_t seed = 1) {
  const RunResult result = run_scenario(scenario, RunOptions{seed, std::nullopt});
  EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message);
  return result.ok() ? result.trace() : trace::Trace{};
}

std::string failures(const trace::Trace& trace) {
  std::string out;
  for (const std::string& f : trace.verdict.failures) out += f + "\n";
  return out;
}

TEST(LinkFaultRunner, BitErrorsTowardsTheBenchShowAsRejectedFramesAndTheDriveStillEnds) {
  const trace::Trace trace = run(forward_with(
      "  - {kind: bit_errors, rate_per_bit: 0.0005, direction: fw_to_host, at: 0.5 s, duration: 2 s}"));
  EXPECT_TRUE(trace.verdict.passed) << failures(trace);
  // About 26 kB reach the bench in the 2 s: 5e-4 x 8 bits x 26 kB = 100 flipped bits, each
  // spoiling one frame (bundled scenarios, seeds 1..8: 69..112 rejected); 20 is far from both
  // that and the 0 of a fault that is not applied.
  EXPECT_GT(trace.link.crc_errors + trace.link.framing_errors, 20U);
  EXPECT_EQ(trace.link.link_losses, 0U);
}

TEST(LinkFaultRunner, BitErrorsTowardsTheFirmwareLeaveTheBenchReceiverClean) {
  const trace::Trace trace = run(forward_with(
      "  - {kind: bit_errors, rate_per_bit: 0.0005, direction: host_to_fw, at: 0.5 s, duration: 2 s}"));
  EXPECT_TRUE(trace.verdict.passed) << failures(trace);
  // The channel acts on the direction it was given only: what the bench receives is intact.
  EXPECT_EQ(trace.link.crc_errors, 0U);
  EXPECT_EQ(trace.link.framing_errors, 0U);
  EXPECT_EQ(trace.link.frames_lost, 0U);
}

TEST(LinkFaultRunner, ASilenceLongerThanTheTimeoutsEndsTheStepLinkLostAndTheWatchdogFlagIsSeen) {
  const trace::Trace trace = run(forward_with("  - {kind: disconnect, at: 1 s, duration: 0.5 s}",
                                              "  mission: failed\n"
                                              "  firmware_flags: {set: [link_watchdog_tripped]}"));
  EXPECT_TRUE(trace.verdict.passed) << failures(trace);
  ASSERT_EQ(trace.steps.size(), 1U);
  EXPECT_EQ(trace.steps[0].termination, "link lost");
  EXPECT_EQ(trace.link.link_losses, 1U);
  // The run went on until the link was back: the disconnect closed at its own end, and the
  // firmware's status after the reconnect still carries the latched flag.
  ASSERT_EQ(trace.faults.size(), 1U);
  EXPECT_EQ(trace.faults[0].end_us, 1'500'000U);
  EXPECT_EQ(trace.firmware.flags & protocol::status_flag::kLinkWatchdogTripped,
            protocol::status_flag::kLinkWatchdogTripped);
}

TEST(LinkFaultRunner, ASilenceTowardsTheFirmwareOnlyTripsItsWatchdogWhileTheBenchStaysConnected) {
  const trace::Trace trace =
      run(forward_with("  - {kind: disconnect, direction: host_to_fw, at: 1 s, duration: 0.4 s}",
                       "  firmware_flags: {set: [link_watchdog_tripped]}"));
  // The bench keeps hearing the firmware, so no link loss; the firmware stopped the motors for
  // the 150 ms past its 250 ms timeout, and the drive resumes and ends at its distance.
  EXPECT_TRUE(trace.verdict.passed) << failures(trace);
  EXPECT_EQ(trace.link.link_losses, 0U);
  ASSERT_EQ(trace.steps.size(), 1U);
  EXPECT_EQ(trace.steps[0].termination, "distance reached");
}

TEST(LinkFaultRunner, AFaultyRunIsTheSameForTheSameSeedAndDiffersForAnother) {
  const Scenario scenario = forward_with(
      "  - {kind: bit_errors, rate_per_bit: 0.001, at: 0.5 s, duration: 1 s}\n"
      "  - {kind: delay, delay: 20 ms, jitter: 10 ms, at: 1.5 s, duration: 1 s}");
  const trace::Trace first = run(scenario, 3);
  EXPECT_EQ(first, run(scenario, 3));
  EXPECT_NE(first.wire_events, run(scenario, 4).wire_events);
}

}  // namespace
}  // namespace hil::bench::scenario
