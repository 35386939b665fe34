// Wheel mix-ups the wheel types refuse at compile time (hil/stack/wheels.hpp). Built by
// tests/unit/stack/wheel_ids/check_compile.cmake: without a HIL_CASE_* definition this file is the
// control, the correct use, and must compile; each case adds one wrong line, marked
// "refused: <CASE>", and the compiler must reject exactly that line.
#include "hil/stack/wheels.hpp"

namespace hil::stack {

double wheel_ids_in_use() {
  MecanumWheels<double> mecanum;
  DifferentialWheels<double> differential;
  mecanum[MecanumWheel::front_right] = 1.0;
  differential[DifferentialWheel::left] = 2.0;
  Wheels<double> robot = mecanum;
  double sum = mecanum[MecanumWheel::back_left] + differential[DifferentialWheel::right] +
               at(robot, MecanumWheel::front_left);
#if defined(HIL_CASE_MECANUM_BY_DIFFERENTIAL_ID)
  sum += mecanum[DifferentialWheel::right];  // refused: MECANUM_BY_DIFFERENTIAL_ID
#elif defined(HIL_CASE_DIFFERENTIAL_BY_MECANUM_ID)
  sum += differential[MecanumWheel::back_left];  // refused: DIFFERENTIAL_BY_MECANUM_ID
#elif defined(HIL_CASE_MECANUM_BY_POSITION)
  sum += mecanum[1];  // refused: MECANUM_BY_POSITION
#elif defined(HIL_CASE_ROBOT_WHEELS_BY_POSITION)
  sum += at(robot, 2);  // refused: ROBOT_WHEELS_BY_POSITION
#elif defined(HIL_CASE_ONE_DRIVETRAIN_AS_THE_OTHER)
  mecanum = differential;  // refused: ONE_DRIVETRAIN_AS_THE_OTHER
#endif
  return sum;
}

}  // namespace hil::stack
