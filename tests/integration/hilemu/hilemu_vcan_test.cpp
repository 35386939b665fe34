// hilemu serving SocketCAN (`--link can:vcan0`), talked to by a host built from the transport's
// CAN endpoint and the protocol's CAN mapping: handshake, telemetry rates, watchdog trip. Run
// through ci/vcan-uml where the kernel has no CAN; anywhere else without vcan0 these tests fail
// saying so, because a skipped vcan test would hide a broken CAN link.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "hil/protocol/can.hpp"
#include "hil/transport/can_endpoint.hpp"
#include "hilemu_process.hpp"
#include "link_session.hpp"
#include "vcan_interface.hpp"

namespace hil::test {
namespace {

namespace proto = hil::protocol;
using std::chrono::milliseconds;

constexpr milliseconds kReadBatch{10};

class CanClient {
 public:
  explicit CanClient(std::unique_ptr<transport::Endpoint> endpoint)
      : endpoint_(std::move(endpoint)) {}

  template <class Message>
  void send(const Message& message) {
    proto::CanFrame frame;
    ASSERT_EQ(sender_.encode(message, frame), proto::Error::Ok);
    // vcan delivers at once; 100 ms only bounds a broken interface.
    const auto sent = endpoint_->write_frame(frame, milliseconds(100));
    ASSERT_TRUE(sent.ok()) << sent.error().message;
  }

  // Reads for the given time in batches of kReadBatch, each stamped with one arrival time:
  // inside User-Mode Linux every system call is a slow trapped one, and a client waking for
  // each of hilemu's 1200 frames/s would take the CPU hilemu needs to keep real time. The
  // socket buffer holds a batch many times over (about 12 frames of 1 KB in 208 KB).
  void pump(milliseconds duration) {
    const auto deadline = Clock::now() + duration;
    for (auto now = Clock::now(); now < deadline; now = Clock::now()) {
      std::this_thread::sleep_for(std::min<Clock::duration>(kReadBatch, deadline - now));
      const auto arrived = Clock::now();
      for (;;) {
        auto frame = endpoint_->read_frame();
        ASSERT_TRUE(frame.ok()) << frame.error().message;
        if (!frame->has_value()) break;
        proto::CanRecord record;
        if (receiver_.accept(**frame, record).status == proto::CanRxStatus::Accepted) {
          log.add(record.id, record.payload, arrived);
        }
      }
    }
  }

  std::uint32_t rejected() const { return receiver_.counters().rejected(); }

  ReceivedLog log;

 private:
  std::unique_ptr<transport::Endpoint> endpoint_;
  // hilemu's board answers as the default node, and the host addresses it by the same id.
  proto::CanSender sender_{proto::kDefaultNodeId};
  proto::CanReceiver receiver_{proto::kDefaultNodeId};
};

class HilemuVcanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto endpoint = transport::open_can(kInterface);
    if (!endpoint.ok()) {
      FAIL() << "the vcan tests need a kernel with SocketCAN and " << kInterface
             << " up; run them as `ci/vcan-uml ctest --test-dir BUILD -L vcan` (User-Mode Linux "
                "when the host kernel lacks CAN). The transport said: "
             << endpoint.error().message;
    }
    client_.emplace(std::move(endpoint).value());
    process_.emplace(std::vector<std::string>{
        "--link", std::string("can:") + kInterface, "--seed", "7", "--plant",
        std::string(HIL_SOURCE_DIR) + "/fixtures/plants/mecanum.yaml"});
    ASSERT_TRUE(process_->started());
    // Start-up loads the plant file and builds the Box2D world: under a second natively,
    // a few inside User-Mode Linux on a loaded machine.
    const auto device = process_->first_line(milliseconds(10000));
    ASSERT_TRUE(device.has_value()) << process_->stderr_text();
    EXPECT_EQ(*device, kInterface);
  }

  void TearDown() override {
    if (!process_) return;
    const auto status = process_->stop(SIGTERM, milliseconds(3000));
    ASSERT_TRUE(status.has_value()) << "hilemu did not stop on SIGTERM";
    // Its closing line says how far it fell behind real time, which explains off rates when
    // User-Mode Linux runs on a loaded machine: recorded always, printed on failure.
    const std::string summary = process_->stderr_text();
    RecordProperty("hilemu_stderr", summary);
    EXPECT_EQ(*status, 0) << summary;
    if (HasFailure()) std::cerr << "hilemu's standard error:\n" << summary;
  }

  // A freshly started process inside User-Mode Linux runs slowly for its first second (every
  // first touch of a page is a trapped fault), which would show as low rates or a late trip:
  // timing is measured in steady state.
  void handshake_and_settle() {
    expect_handshake(*client_, 4);
    keep_alive(*client_, milliseconds(1000));
  }

  std::optional<CanClient> client_;
  std::optional<HilemuProcess> process_;
};

TEST_F(HilemuVcanTest, Handshakes) { expect_handshake(*client_, 4); }

TEST_F(HilemuVcanTest, TelemetryArrivesAtTheSpecifiedRates) {
  handshake_and_settle();
  // vcan itself loses nothing at this load (about 1200 frames/s).
  expect_specified_rates(measure_telemetry_rates(*client_, milliseconds(2000)));
  EXPECT_EQ(client_->rejected(), 0U);
}

TEST_F(HilemuVcanTest, WatchdogTripsAfterTheClientGoesSilent) {
  handshake_and_settle();
  const WatchdogTrip trip = measure_watchdog_trip(*client_, milliseconds(600));
  ASSERT_TRUE(trip.drove) << "the PWM command never took effect";
  ASSERT_TRUE(trip.trip_ms.has_value()) << "the watchdog did not trip within 600 ms";
  // The firmware trips 250 ms after the last frame it received, to the control period; what
  // the client sees adds the 5 ms telemetry period, hilemu's output batching of up to 2 ms,
  // this client's 10 ms read batches and scheduling latency inside User-Mode Linux, hence
  // 80 ms above. It can never come before the timeout (less the few ms the frame took to
  // arrive): batching only stamps arrivals later.
  RecordProperty("watchdog_trip_seen_after_ms", std::to_string(*trip.trip_ms));
  EXPECT_GE(*trip.trip_ms, 245.0);
  EXPECT_LE(*trip.trip_ms, 330.0);
  EXPECT_TRUE(trip.fault_reported);
}

}  // namespace
}  // namespace hil::test
