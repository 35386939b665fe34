// The bench's end of hilemu's control channel: what it reads from hilemu's records and what it
// writes for the fault engine's state (docs/hilemu-control.md).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "hil/bench/hilemu_client/hilemu_control.hpp"

namespace hil::bench::hilemu_client {
namespace {

TEST(HilemuControlRecord, ReadsATruthRecord) {
  const ControlRecord record = decode_control_record(
      R"({"type":"truth","time_us":120000,"x_m":0.25,"y_m":-0.5,"heading_rad":1.5,)"
      R"("wheel_speed_rad_s":[1.0,-2.0,3.0,4.5]})");
  const auto* truth = std::get_if<TruthSample>(&record);
  ASSERT_NE(truth, nullptr);
  EXPECT_EQ(truth->time_us, 120000U);
  // Exact: JSON numbers with few digits parse to the same doubles.
  EXPECT_EQ(truth->pose_world.x_m, 0.25);
  EXPECT_EQ(truth->pose_world.y_m, -0.5);
  EXPECT_EQ(truth->pose_world.heading_rad, 1.5);
  ASSERT_EQ(truth->wheel_count, 4);
  EXPECT_EQ(truth->wheel_speed_rad_s[1], -2.0);
  EXPECT_EQ(truth->wheel_speed_rad_s[3], 4.5);
}

TEST(HilemuControlRecord, AnErrorRecordIsARefusalWithHilemusMessage) {
  const ControlRecord record =
      decode_control_record(R"({"type":"error","message":"'noise_scale' must be a number"})");
  const auto* refusal = std::get_if<ControlRefusal>(&record);
  ASSERT_NE(refusal, nullptr);
  EXPECT_EQ(refusal->message, "'noise_scale' must be a number");
}

TEST(HilemuControlRecord, AnythingElseIsGarbageSayingWhy) {
  for (const char* line :
       {"hilemu: not json", R"({"no_type":1})", R"({"type":"truth","x_m":0})",
        R"({"type":"truth","time_us":1,"x_m":0,"y_m":0,"heading_rad":0,"wheel_speed_rad_s":[0,0,0,0,0]})",
        R"({"type":"truth","time_us":-1,"x_m":0,"y_m":0,"heading_rad":0,"wheel_speed_rad_s":[]})",
        R"({"type":"telemetry"})"}) {
    const ControlRecord record = decode_control_record(line);
    const auto* garbage = std::get_if<ControlGarbage>(&record);
    ASSERT_NE(garbage, nullptr) << line;
    EXPECT_FALSE(garbage->why.empty()) << line;
  }
}

TEST(HilemuControlRecord, PlantFaultsCarryEveryKnob) {
  emulator::plant::PlantFaults faults;
  faults.port_permutation = {1, 0, 2, 3};
  faults.wheel_blocked[2] = true;
  faults.motor_reversed[3] = true;
  faults.noise_scale = 2.5;
  faults.low_friction_patches_enabled = false;
  const nlohmann::json record = nlohmann::json::parse(encode_plant_faults(faults));
  EXPECT_EQ(record.at("type"), "plant_faults");
  EXPECT_EQ(record.at("port_permutation"), nlohmann::json({1, 0, 2, 3}));
  EXPECT_EQ(record.at("wheel_blocked")[2], true);
  EXPECT_EQ(record.at("wheel_blocked")[0], false);
  EXPECT_EQ(record.at("motor_reversed")[3], true);
  EXPECT_EQ(record.at("noise_scale"), 2.5);
  EXPECT_EQ(record.at("low_friction_patches_enabled"), false);
  // Every knob hilemu takes, and the type: the record is the whole state, not a change.
  EXPECT_EQ(record.size(), 12U);
  EXPECT_EQ(nlohmann::json::parse(encode_firmware_reset()), nlohmann::json({{"type", "reset_firmware"}}));
}

TEST(HilemuControlRecord, KnobsScaleNoiseAndTurnTheBiasIntoDegrees) {
  faults::PlantFaultState state;
  state.noise_scale = 2.0;
  state.imu_yaw_rate_bias_rad_s = 0.5;
  state.motor_dead[1] = true;
  const emulator::plant::PlantFaults knobs = plant_knobs(state, 3.0);
  // Exact: 2 * 3 and the degree conversion of 0.5 rad/s are computed the same way here.
  EXPECT_EQ(knobs.noise_scale, 6.0);
  EXPECT_NEAR(knobs.imu_extra_bias_dps, 28.6478897565, 1e-9);  // 0.5 rad in degrees, to 1e-9
  EXPECT_TRUE(knobs.motor_dead[1]);
  EXPECT_FALSE(knobs.motor_dead[0]);
}

}  // namespace
}  // namespace hil::bench::hilemu_client
