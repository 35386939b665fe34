// HilemuProcess: the bench starting hilemu (and, for the failure paths hilemu itself cannot be
// made to show, a shell standing in for it), waiting for its device line, stopping it, and
// saying why when it fails.
#include "hil/bench/hilemu_client/hilemu_process.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "hil/transport/open_link.hpp"

namespace hil::bench::hilemu_client {
namespace {

using std::chrono::milliseconds;
using ::testing::HasSubstr;

const std::filesystem::path kHilemu = HILEMU_EXE;
const std::string kPlant = std::string(HIL_SOURCE_DIR) + "/fixtures/plants/mecanum.yaml";

HilemuOptions shell(const std::string& script) {
  HilemuOptions options;
  options.executable = "/bin/sh";
  options.arguments = {"-c", script};
  return options;
}

// Polls until the process exits; 3 s bounds a shell that exits at once on a loaded machine.
std::optional<HilemuExit> wait_for_exit(HilemuProcess& process) {
  const auto deadline = std::chrono::steady_clock::now() + milliseconds(3000);
  while (std::chrono::steady_clock::now() < deadline) {
    if (auto exit = process.poll_exit()) return exit;
    std::this_thread::sleep_for(milliseconds(10));
  }
  return std::nullopt;
}

TEST(HilemuProcess, ServesAPtyAndStopsCleanlyOnSigterm) {
  HilemuOptions options;
  options.executable = kHilemu;
  options.arguments = {"--link", "pty", "--plant", kPlant};
  auto process = HilemuProcess::start(options);
  ASSERT_TRUE(process.ok()) << process.error().message;
  EXPECT_THAT(process->device(), ::testing::StartsWith("/dev/pts/"));
  // Serving: its telemetry arrives on the pty it named (2 s bounds a loaded machine).
  auto client = transport::open_link(transport::PtyPathLink{process->device()});
  ASSERT_TRUE(client.ok()) << client.error().message;
  const auto readable = (*client)->wait_readable(milliseconds(2000));
  ASSERT_TRUE(readable.ok() && *readable) << process->stderr_tail();
  EXPECT_FALSE(process->poll_exit().has_value());
  const HilemuExit exit = process->stop();
  EXPECT_TRUE(exit.clean()) << exit.describe() << "\n" << process->stderr_tail();
  // Its closing line, written after SIGTERM, is in the tail: the pipe was drained to the end.
  EXPECT_THAT(process->stderr_tail(), HasSubstr("hilemu: stopped after"));
  EXPECT_EQ(process->stop().exit_code, 0) << "stop() is idempotent";
}

TEST(HilemuProcess, ABadPlantFileEndsStartWithHilemusOwnMessage) {
  HilemuOptions options;
  options.executable = kHilemu;
  options.arguments = {"--link", "pty", "--plant", std::string(HIL_SOURCE_DIR) + "/no/such.yaml"};
  auto process = HilemuProcess::start(options);
  ASSERT_FALSE(process.ok());
  EXPECT_EQ(process.error().code, transport::ErrorCode::kPeerClosed);
  EXPECT_THAT(process.error().message, HasSubstr("exit status 2"));
  EXPECT_THAT(process.error().message, HasSubstr("no/such.yaml"));
  EXPECT_THAT(process.error().message, HasSubstr("--plant"));
}

TEST(HilemuProcess, AMissingExecutableIsNamed) {
  HilemuOptions options;
  options.executable = std::filesystem::path(HIL_BINARY_DIR) / "no-such-hilemu";
  auto process = HilemuProcess::start(options);
  ASSERT_FALSE(process.ok());
  EXPECT_EQ(process.error().code, transport::ErrorCode::kDeviceMissing);
  EXPECT_THAT(process.error().message, HasSubstr("no-such-hilemu"));
}

TEST(HilemuProcess, AFileTheKernelCannotExecuteIsReported) {
  const std::filesystem::path fake = std::filesystem::path(HIL_BINARY_DIR) /
                                     ("not-an-executable-" + std::to_string(::getpid()));
  std::ofstream(fake) << "\x01\x02 neither ELF nor a script\n";
  std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  HilemuOptions options;
  options.executable = fake;
  auto process = HilemuProcess::start(options);
  std::filesystem::remove(fake);
  ASSERT_FALSE(process.ok());
  EXPECT_EQ(process.error().code, transport::ErrorCode::kIo);
  EXPECT_THAT(process.error().message, HasSubstr("cannot execute"));
  EXPECT_THAT(process.error().message, HasSubstr("Exec format error"));
}

TEST(HilemuProcess, NoDeviceLineWithinTheTimeoutStopsTheProcess) {
  HilemuOptions options = shell("exec sleep 10");
  options.ready_timeout = milliseconds(200);
  const auto started = std::chrono::steady_clock::now();
  auto process = HilemuProcess::start(options);
  ASSERT_FALSE(process.ok());
  EXPECT_EQ(process.error().code, transport::ErrorCode::kTimeout);
  EXPECT_THAT(process.error().message, HasSubstr("within 200 ms"));
  EXPECT_THAT(process.error().message, HasSubstr("killed by signal SIGTERM"));
  // Far below the 10 s sleep: the process was stopped, not waited for.
  EXPECT_LT(std::chrono::steady_clock::now() - started, milliseconds(3000));
}

TEST(HilemuProcess, IgnoringSigtermEarnsSigkillAfterTheBound) {
  HilemuOptions options = shell("trap '' TERM; echo ready; exec sleep 10");
  options.stop_timeout = milliseconds(300);
  auto process = HilemuProcess::start(options);
  ASSERT_TRUE(process.ok()) << process.error().message;
  EXPECT_EQ(process->device(), "ready");
  const auto stopping = std::chrono::steady_clock::now();
  const HilemuExit exit = process->stop();
  const auto took = std::chrono::steady_clock::now() - stopping;
  EXPECT_TRUE(exit.killed);
  EXPECT_EQ(exit.signal, SIGKILL);
  EXPECT_FALSE(exit.clean());
  EXPECT_THAT(exit.describe(), HasSubstr("SIGKILL was sent"));
  // Not before the bound; the upper limit only covers scheduling on a loaded machine.
  EXPECT_GE(took, milliseconds(300));
  EXPECT_LT(took, milliseconds(2500));
}

TEST(HilemuProcess, AnExitWhileServingIsSeenWithItsStatusAndStderr) {
  auto process = HilemuProcess::start(shell("echo ready; echo 'link failed: gone' >&2; exit 1"));
  ASSERT_TRUE(process.ok()) << process.error().message;
  const auto exit = wait_for_exit(*process);
  ASSERT_TRUE(exit.has_value());
  EXPECT_EQ(exit->exit_code, 1);
  EXPECT_THAT(exit->describe(), HasSubstr("exit status 1"));
  EXPECT_THAT(process->stderr_tail(), HasSubstr("link failed: gone"));
}

TEST(HilemuProcess, TheStderrTailKeepsTheLastWholeLines) {
  // 400 numbered lines of 21 bytes, about twice the tail.
  auto process = HilemuProcess::start(shell(
      "echo ready; i=0; while [ $i -lt 400 ]; do printf 'stderr line %08d\\n' $i >&2; "
      "i=$((i+1)); done"));
  ASSERT_TRUE(process.ok()) << process.error().message;
  ASSERT_TRUE(wait_for_exit(*process).has_value());
  const std::string tail = process->stderr_tail();
  EXPECT_LE(tail.size(), HilemuProcess::kStderrTailBytes);
  EXPECT_GT(tail.size(), HilemuProcess::kStderrTailBytes - 64);
  EXPECT_EQ(tail.rfind("stderr line 00000399\n"), tail.size() - 21);
  EXPECT_EQ(tail.find("stderr line "), 0U) << "the first line is whole";
}

}  // namespace
}  // namespace hil::bench::hilemu_client
