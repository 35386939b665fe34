// The real-time session over a pty against hilemu (a few seconds of wall clock per test).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <thread>

#include "hil/bench/session/session_factory.hpp"
#include "hil/bench/scenario/scenario_file.hpp"
#include "hil/stack/dsl.hpp"

namespace hil::bench::session {
namespace {

const std::string kHilemu = HILEMU_EXE;

SessionRequest request_for(const transport::LinkSpec& link) {
  const scenario::Scenario scenario =
      scenario::load_scenario_file(std::string(HIL_SOURCE_DIR) +
                                       "/fixtures/scenarios/wheel_order/mecanum_forward.yaml",
                                   "mecanum_forward")
          .scenario;
  SessionRequest request;
  request.link = link;
  request.emulator.plant = scenario.plant;
  request.emulator.firmware = scenario.firmware;
  request.emulator.robot = scenario.robot;
  request.plant_file = scenario.plant.source;
  request.map_file = std::string(HIL_SOURCE_DIR) + "/fixtures/maps/open_floor.yaml";
  request.hilemu = kHilemu;
  return request;
}

std::unique_ptr<RealtimeSession> connected(const SessionRequest& request) {
  auto opened = open_realtime_session(request);
  if (!opened) {
    ADD_FAILURE() << opened.error().message;
    return nullptr;
  }
  const ConnectResult connect = (*opened)->connect();
  EXPECT_TRUE(connect.ok) << connect.error;
  return std::move(opened).value();
}

// Drives until the mission ends, at most 10 s of wall clock.
stack::RunState drive(RealtimeSession& session, double cm) {
  session.start(stack::dsl::drive_forward({.cm = cm, .speed = 0.6}));
  stack::RunState state = session.runner().state().run;
  const std::uint64_t end_us = session.now_us() + 10'000'000;
  while (state == stack::RunState::running && session.now_us() < end_us) state = session.tick();
  return state;
}

TEST(RealtimeSession, SpawnedHilemuDrivesInRealTimeWithGroundTruth) {
  auto session = connected(request_for(transport::PtySpawnLink{}));
  ASSERT_TRUE(session);
  ASSERT_TRUE(session->truth().has_value());
  const double start_x_m = session->truth()->pose_world.x_m;
  EXPECT_EQ(drive(*session, 20.0), stack::RunState::succeeded);
  // 20 cm: the in-process scenario holds 2 cm too; real time adds one truth period (10 ms) of lag.
  EXPECT_NEAR(session->truth()->pose_world.x_m - start_x_m, 0.20, 0.02);
  std::vector<std::uint32_t> periods = session->tick_periods_us();
  ASSERT_GT(periods.size(), 50U);
  const auto middle = periods.begin() + static_cast<std::ptrdiff_t>(periods.size() / 2);
  std::nth_element(periods.begin(), middle, periods.end());
  // The median tick period is the robot's 10 ms; 1.5 ms covers a loaded machine's scheduling.
  EXPECT_NEAR(periods[periods.size() / 2], 10'000.0, 1'500.0);
  EXPECT_FALSE(session->wire_log().host_to_firmware.empty());
  EXPECT_TRUE(session->failure().empty()) << session->failure();
}

TEST(RealtimeSession, PlantFaultsReachTheSpawnedHilemu) {
  auto session = connected(request_for(transport::PtySpawnLink{}));
  ASSERT_TRUE(session);
  auto applier = session->fault_applier(1.0);
  ASSERT_TRUE(applier);
  faults::PlantFaultState blocked;
  blocked.wheel_blocked = {true, true, true, true};
  applier->apply(blocked);
  const double start_x_m = session->truth()->pose_world.x_m;
  EXPECT_EQ(drive(*session, 20.0), stack::RunState::failed);  // stalled: nothing turns
  // Blocked wheels do not roll; 5 mm allows for the chassis settling on its contacts.
  EXPECT_NEAR(session->truth()->pose_world.x_m - start_x_m, 0.0, 0.005);
  EXPECT_EQ(session->runner().state().finished_steps.front().reason, stack::TerminationReason::stalled);
}

TEST(RealtimeSession, ALinkTheBenchDidNotSpawnHasNoTruthAndNoPlant) {
  hilemu_client::HilemuOptions options;
  options.executable = kHilemu;
  options.arguments = {"--link", "pty", "--plant", request_for(transport::PtySpawnLink{}).plant_file};
  auto hilemu = hilemu_client::HilemuProcess::start(options);
  ASSERT_TRUE(hilemu) << hilemu.error().message;
  auto session = connected(request_for(transport::PtyPathLink{hilemu->device()}));
  ASSERT_TRUE(session);
  EXPECT_FALSE(session->truth().has_value());
  EXPECT_EQ(session->fault_applier(1.0), nullptr);
  EXPECT_EQ(session->link_spec(), transport::LinkSpec{transport::PtyPathLink{hilemu->device()}});
}

TEST(RealtimeSession, ARefusedControlRecordBreaksTheChannelSayingWhy) {
  hilemu_client::HilemuOptions options;
  options.executable = kHilemu;
  options.arguments = {"--link", "pty", "--plant", request_for(transport::PtySpawnLink{}).plant_file, "--control", "stdio"};
  options.control_channel = true;
  auto hilemu = hilemu_client::HilemuProcess::start(options);
  ASSERT_TRUE(hilemu) << hilemu.error().message;
  hilemu_client::HilemuControl control(*hilemu);
  ASSERT_TRUE(control.send(R"({"type":"plant_faults","noise_scale":"loud"})"));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (control.poll() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_NE(control.failure().find("'noise_scale' must be a number"), std::string::npos)
      << control.failure();
  EXPECT_GT(control.truth_records(), 0U);
}

}  // namespace
}  // namespace hil::bench::session
