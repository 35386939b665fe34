// A project outside hilbench: links the installed hil::protocol and hil::stack and uses both,
// so a missing header, library or dependency in the exported package fails this build or run.
#include <cmath>
#include <cstdio>
#include <string>

#include "hil/protocol/protocol.hpp"
#include "hil/stack/kinematics.hpp"

int main() {
  namespace proto = hil::protocol;
  proto::CanFrame frame;
  const proto::MotorPwm sent{.motor = 2, .duty_counts = -123};
  if (proto::encode_can(sent, proto::kDefaultNodeId, 0, frame) != proto::Error::Ok) {
    std::puts("encode_can failed");
    return 1;
  }
  proto::CanRecord record;
  proto::MotorPwm received;
  if (proto::parse_can(frame, record) != proto::Error::Ok ||
      proto::decode_payload(record.payload, received) != proto::Error::Ok || !(received == sent)) {
    std::puts("CAN round trip failed");
    return 1;
  }

  const hil::stack::Kinematics mecanum(
      {hil::stack::Drivetrain::mecanum, 0.0375, 0.20, 0.18});
  const hil::stack::Wheels<double> wheels = mecanum.inverse({0.2, 0.0, 0.0});
  if (hil::stack::drivetrain_of(wheels) != hil::stack::Drivetrain::mecanum) {
    std::puts("mecanum inverse kinematics gave another drivetrain's wheels");
    return 1;
  }
  // Forward travel: every wheel at vx / r.
  bool right = true;
  hil::stack::for_each_wheel(wheels, [&](auto wheel, double rad_s) {
    if (std::abs(rad_s - 0.2 / 0.0375) > 1e-12) {
      std::printf("mecanum inverse kinematics wrong on %s\n",
                  std::string(hil::stack::to_string(wheel)).c_str());
      right = false;
    }
  });
  if (!right) return 1;
  std::puts("consumer: protocol and stack from the installed package work");
  return 0;
}
