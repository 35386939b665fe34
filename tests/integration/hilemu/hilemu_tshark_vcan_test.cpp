// A live capture with `tshark -i vcan0` while hilemu serves `can:vcan0` and a host drives it:
// every captured frame, decoded by tshark with the generated dissector, must give what the
// bench's own decoder (`hilbench frame decode`) makes of the same frame's bytes. Label vcan: run
// through ci/vcan-uml; without vcan0 or tshark it fails saying so, it never skips.
#include <gtest/gtest.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <optional>
#include <thread>

#include "hil/protocol/can.hpp"
#include "hil/transport/can_endpoint.hpp"
#include "hilemu_process.hpp"
#include "tshark.hpp"
#include "vcan_interface.hpp"

namespace hil::test {
namespace {

namespace text = protocol::text;
using std::chrono::milliseconds;

// About a quarter second of traffic (hilemu sends some 1200 frames/s, the host 410): both
// directions, and few enough that tshark decodes them quickly inside User-Mode Linux.
constexpr int kPackets = 400;

// Hello once, then every 10 ms a velocity command to each motor and every 100 ms a Heartbeat,
// reading what arrives so the socket never backs up, until stop is set.
void drive(transport::Endpoint& endpoint, const std::atomic<bool>& stop) {
  protocol::CanSender sender{protocol::kDefaultNodeId};
  const auto send = [&](const auto& message) {
    protocol::CanFrame frame;
    ASSERT_EQ(sender.encode(message, frame), protocol::Error::Ok);
    const auto sent = endpoint.write_frame(frame, milliseconds(100));
    ASSERT_TRUE(sent.ok()) << sent.error().message;
  };
  send(protocol::Hello{protocol::kProtocolVersion});
  for (int tick = 0; !stop; ++tick) {
    if (tick % 10 == 0) {
      send(protocol::Heartbeat{500});
    }
    for (std::uint8_t motor = 0; motor < 4; ++motor) {
      send(protocol::MotorVelocity{motor, static_cast<std::int16_t>(150 + 50 * motor)});
    }
    std::this_thread::sleep_for(milliseconds(10));
    for (auto frame = endpoint.read_frame(); frame.ok() && frame->has_value(); frame = endpoint.read_frame()) {
    }
  }
}

TEST(HilemuTsharkVcan, ALiveCaptureOfBothDirectionsDecodesAsTheBenchDecodes) {
  // Each tshark start takes about half a minute inside User-Mode Linux (its libraries page in
  // through hostfs), so there are two: the live capture decoded as it comes, and the frames'
  // bytes read back without the dissector for the bench's decoder. hilemu starts once the capture runs: started earlier, its
  // real-time loop would slow tshark's start-up several times over on UML's one CPU.
  ASSERT_EQ(tshark_missing(), "");
  auto endpoint = transport::open_can(kInterface);
  ASSERT_TRUE(endpoint.ok()) << "this test needs SocketCAN and " << kInterface
                             << " up; run it as `ci/vcan-uml ctest --test-dir BUILD -L vcan`. The transport said: "
                             << endpoint.error().message;
  const std::filesystem::path capture = std::filesystem::path(::testing::TempDir()) / "hil_live_vcan0.pcapng";
  std::filesystem::remove(capture);
  std::atomic<bool> captured{false};
  TsharkRows decoded;
  std::thread tshark([&] {
    decoded = tshark_live_fields(kInterface, kPackets, capture.string(), comparison_fields());
    captured = true;
  });
  // dumpcap creates the file when the capture starts.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(180);
  while (!captured && !std::filesystem::exists(capture) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(milliseconds(100));
  }
  const bool capturing = std::filesystem::exists(capture);
  std::optional<HilemuProcess> hilemu;
  if (capturing) {
    hilemu.emplace(std::vector<std::string>{"--link", std::string("can:") + kInterface, "--plant",
                                            std::string(HIL_SOURCE_DIR) + "/fixtures/plants/mecanum.yaml"});
    EXPECT_TRUE(hilemu->started() && hilemu->first_line(milliseconds(10000)).has_value()) << hilemu->stderr_text();
    drive(**endpoint, captured);
  }
  tshark.join();
  ASSERT_TRUE(capturing) << "tshark did not start capturing on " << kInterface << " within 180 s: " << decoded.problem;
  const auto stopped = hilemu->stop(SIGTERM, milliseconds(3000));
  EXPECT_TRUE(stopped.has_value() && *stopped == 0) << hilemu->stderr_text();
  ASSERT_EQ(decoded.problem, "");

  const BenchCapture bench = bench_decode(capture.string());
  ASSERT_EQ(bench.problem, "");
  ASSERT_EQ(decoded.rows.size(), static_cast<std::size_t>(kPackets));
  const FieldComparison comparison = compare_capture(decoded.rows, bench.packets);
  std::printf("live capture on %s: %zu frames captured, %zu decoded (%zu host to firmware, %zu firmware to host); %s\n",
              kInterface, bench.packets.size(), decoded.rows.size(), bench.host_to_firmware, bench.firmware_to_host,
              comparison.summary().c_str());
  EXPECT_TRUE(comparison.differences.empty()) << comparison.details();
  EXPECT_EQ(comparison.equal, comparison.compared);
  EXPECT_GT(bench.host_to_firmware, 0U) << "the capture holds no host frame";
  EXPECT_GT(bench.firmware_to_host, 0U) << "the capture holds no firmware frame";
}

}  // namespace
}  // namespace hil::test
