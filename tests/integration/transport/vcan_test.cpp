// The SocketCAN transport against can-utils, the independent reference clients, on a real vcan0.
// Run through ci/vcan-uml where the kernel has no CAN; anywhere else without vcan0 these tests
// fail saying so, because a skipped vcan test would hide a broken CAN transport.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <fstream>
#include <thread>
#include <vector>

#include "hil/transport/can_endpoint.hpp"
#include "hil/protocol/candump.hpp"

namespace hil::transport {
namespace {

namespace text = hil::protocol::text;
using text::CandumpRecord;

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr const char* kInterface = "vcan0";
// Bounds that only stop a broken test: starting a can-utils process inside User-Mode Linux on a
// loaded 2-core machine was measured at over a second, and vcan itself delivers in microseconds.
constexpr auto kToolLimit = 10s;
constexpr auto kDeliveryLimit = 5s;

// A can-utils process with its standard output captured.
class Tool {
 public:
  explicit Tool(std::vector<std::string> argv) : name_(argv.front()) {
    int out[2];
    EXPECT_EQ(::pipe(out), 0);
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(out[1], STDOUT_FILENO);
      ::close(out[0]);
      ::close(out[1]);
      std::vector<char*> args;
      for (auto& arg : argv) args.push_back(arg.data());
      args.push_back(nullptr);
      ::execvp(args[0], args.data());
      ::_exit(127);
    }
    ::close(out[1]);
    out_ = out[0];
  }
  ~Tool() {
    if (running()) ::kill(pid_, SIGKILL);
    wait_for(1s);
    ::close(out_);
  }
  Tool(const Tool&) = delete;
  Tool& operator=(const Tool&) = delete;

  bool running() {
    if (exited_) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) != pid_) return true;
    exited_ = true;
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return false;
  }
  // The exit code, or -1 if it still ran after `limit` (it is killed then).
  int wait_for(std::chrono::milliseconds limit) {
    const auto deadline = Clock::now() + limit;
    while (running() && Clock::now() < deadline) std::this_thread::sleep_for(2ms);
    if (running()) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
      exited_ = true;
      return -1;
    }
    return exit_code_;
  }
  std::string output() {
    std::string text;
    std::array<char, 4096> chunk{};
    for (ssize_t n; (n = ::read(out_, chunk.data(), chunk.size())) > 0;) {
      text.append(chunk.data(), static_cast<std::size_t>(n));
    }
    return text;
  }
  void expect_ran(int code) const {
    EXPECT_NE(code, 127) << name_ << " is not installed: apt-get install can-utils";
    EXPECT_EQ(code, 0) << name_ << " failed";
  }

 private:
  std::string name_;
  pid_t pid_ = -1;
  int out_ = -1;
  bool exited_ = false;
  int exit_code_ = -1;
};

class Vcan : public ::testing::Test {
 protected:
  // Every test, including those only between can-utils tools, first proves CAN is here, so a
  // missing vcan0 gives this one message instead of tool failures.
  void SetUp() override {
    auto probe = open_can(kInterface);
    if (!probe.ok()) {
      FAIL() << "the vcan tests need a kernel with SocketCAN and " << kInterface
             << " up; run them as `ci/vcan-uml ctest -L vcan` (User-Mode Linux when the host "
                "kernel lacks CAN). The transport said: "
             << probe.error().message;
    }
  }

  static std::unique_ptr<Endpoint> open_endpoint() {
    auto opened = open_can(kInterface);
    EXPECT_TRUE(opened.ok()) << opened.error().message;
    return opened.ok() ? std::move(opened).value() : nullptr;
  }

  // Sequence-numbered frames, so a capture that started late still shows which ones it saw.
  static protocol::CanFrame numbered(std::uint8_t sequence) {
    return protocol::CanFrame{0x2A0, 4, {sequence, 0xC0, 0xFF, 0xEE}};
  }

  static std::optional<protocol::CanFrame> receive(Endpoint& endpoint) {
    const auto deadline = Clock::now() + kDeliveryLimit;
    while (Clock::now() < deadline) {
      auto frame = endpoint.read_frame();
      EXPECT_TRUE(frame.ok()) << frame.error().message;
      if (!frame.ok()) return std::nullopt;
      if (frame->has_value()) return *frame;
      (void)endpoint.wait_readable(10ms);
    }
    return std::nullopt;
  }

  // candump -L -n COUNT, fed by `send(i)` every few ms until it has COUNT frames: candump has
  // no "listening" signal, so sending until it is satisfied avoids guessing a start-up delay.
  template <typename Send>
  static std::vector<CandumpRecord> capture(int count, Send send) {
    Tool candump({"candump", "-L", "-n", std::to_string(count), kInterface});
    const auto deadline = Clock::now() + kToolLimit;
    for (std::uint8_t i = 0; candump.running() && Clock::now() < deadline; ++i) {
      send(i);
      std::this_thread::sleep_for(5ms);
    }
    candump.expect_ran(candump.wait_for(kToolLimit));
    const auto lines = text::read_candump_log(candump.output(), "candump -L output");
    EXPECT_TRUE(lines.ok()) << lines.error();
    std::vector<CandumpRecord> records;
    for (const text::CandumpLogLine& line : lines.ok() ? lines.value() : std::vector<text::CandumpLogLine>{}) {
      records.push_back(line.record);
    }
    return records;
  }

  static void expect_consecutive(const std::vector<CandumpRecord>& records, std::size_t count) {
    ASSERT_EQ(records.size(), count);
    for (std::size_t i = 0; i < records.size(); ++i) {
      const auto& frame = records[i].frame;
      EXPECT_EQ(records[i].interface, kInterface);
      const auto want = numbered(static_cast<std::uint8_t>(records[0].frame.data[0] + i));
      EXPECT_EQ(frame.id, want.id);
      ASSERT_EQ(frame.len, want.len);
      for (std::size_t b = 0; b < frame.len; ++b) EXPECT_EQ(frame.data[b], want.data[b]) << i;
      if (i > 0) {
        EXPECT_GE(records[i].timestamp, records[i - 1].timestamp);
      }
    }
  }
};

TEST_F(Vcan, CandumpReceivesWhatTheTransportSendsAndItsLogReadsBack) {
  auto endpoint = open_endpoint();
  ASSERT_TRUE(endpoint);
  const auto records = capture(5, [&](std::uint8_t i) {
    auto sent = endpoint->write_frame(numbered(i), 10ms);
    EXPECT_TRUE(sent.ok()) << sent.error().message;
  });
  expect_consecutive(records, 5);
}

TEST_F(Vcan, CandumpLogOfCansendTrafficIsReadByTheReader) {
  const auto records = capture(3, [](std::uint8_t i) {
    char frame[32];
    std::snprintf(frame, sizeof frame, "2A0#%02XC0FFEE", static_cast<unsigned>(i));
    Tool cansend({"cansend", kInterface, frame});
    cansend.expect_ran(cansend.wait_for(kToolLimit));
  });
  expect_consecutive(records, 3);
}

TEST_F(Vcan, TransportReceivesWhatCansendSendsIgnoringForeignFrames) {
  auto endpoint = open_endpoint();
  ASSERT_TRUE(endpoint);
  // Extended and remote frames are not the protocol's, so the kernel filter must drop them.
  for (const char* frame : {"12345678#01", "321#R", "321#0102030405060708"}) {
    Tool cansend({"cansend", kInterface, frame});
    cansend.expect_ran(cansend.wait_for(kToolLimit));
  }
  const auto got = receive(*endpoint);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->id, 0x321);
  ASSERT_EQ(got->len, 8);
  for (std::uint8_t b = 0; b < 8; ++b) EXPECT_EQ(got->data[b], b + 1);
  auto extra = endpoint->read_frame();
  ASSERT_TRUE(extra.ok());
  EXPECT_FALSE(extra->has_value());
}

TEST_F(Vcan, TwoEndpointsExchangeFramesInOrder) {
  auto bench = open_endpoint();
  auto board = open_endpoint();
  ASSERT_TRUE(bench && board);
  constexpr int kFrames = 200;  // well under vcan's default 1000-frame queue, so none drop
  for (int i = 0; i < kFrames; ++i) {
    auto sent = bench->write_frame(numbered(static_cast<std::uint8_t>(i)), 10ms);
    ASSERT_TRUE(sent.ok()) << sent.error().message;
  }
  for (int i = 0; i < kFrames; ++i) {
    const auto got = receive(*board);
    ASSERT_TRUE(got.has_value()) << "frame " << i << " never arrived";
    EXPECT_EQ(got->data[0], static_cast<std::uint8_t>(i));
  }
  ASSERT_TRUE(board->write_frame(protocol::CanFrame{0x010, 0, {}}, 10ms).ok());
  const auto reply = receive(*bench);
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->id, 0x010);
  EXPECT_EQ(reply->len, 0);
}

TEST_F(Vcan, NonCanInterfaceAndBadFramesAreRefused) {
  auto loopback = open_can("lo");
  ASSERT_FALSE(loopback.ok());
  EXPECT_EQ(loopback.error().code, ErrorCode::kNoSuchInterface);
  EXPECT_NE(loopback.error().message.find("'lo' is not a CAN interface"), std::string::npos)
      << loopback.error().message;
  auto endpoint = open_endpoint();
  ASSERT_TRUE(endpoint);
  // An id past 11 bits would be sent as another frame's id if it were masked silently.
  auto too_wide = endpoint->write_frame(protocol::CanFrame{0x800, 1, {0}}, 10ms);
  ASSERT_FALSE(too_wide.ok());
  EXPECT_EQ(too_wide.error().code, ErrorCode::kInvalidFrame);
  EXPECT_NE(too_wide.error().message.find("not an 11-bit data frame"), std::string::npos);
  auto bytes = endpoint->read_bytes(std::span<std::uint8_t>{});
  ASSERT_FALSE(bytes.ok());
  EXPECT_EQ(bytes.error().code, ErrorCode::kWrongMedium);
}

TEST_F(Vcan, CanplayerReplaysALogTheBenchWrote) {
  auto endpoint = open_endpoint();
  ASSERT_TRUE(endpoint);
  const std::string path = std::string(HIL_BINARY_DIR) + "/vcan_replay_test.log";
  {
    std::ofstream file(path);
    for (std::uint8_t i = 0; i < 4; ++i) {
      CandumpRecord record;
      record.timestamp = 1'700'000'000'000'000us + std::chrono::milliseconds{i};
      record.interface = kInterface;
      record.frame = numbered(i);
      file << text::format_candump_line(record) << '\n';
    }
  }
  Tool canplayer({"canplayer", "-I", path});
  canplayer.expect_ran(canplayer.wait_for(kToolLimit));
  for (std::uint8_t i = 0; i < 4; ++i) {
    const auto got = receive(*endpoint);
    ASSERT_TRUE(got.has_value()) << "replayed frame " << int{i} << " never arrived";
    EXPECT_EQ(got->id, numbered(i).id);
    EXPECT_EQ(got->data[0], i);
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace hil::transport
