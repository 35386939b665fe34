"""A mecanum mission as a team writes it: out of the start box, across to the shelf, turn to face
it, then creep forward until the bumper (digital input 0) or a time limit says stop.

Run it with the bench: `pytest examples/python` (test_mecanum_mission.py), or from Python:

    from hilbench import Bench
    import mecanum_mission
    bench = Bench("fixtures/robots/mecanum.yaml", "fixtures/plants/mecanum.yaml",
                  map="fixtures/maps/open_floor.yaml")
    bench.run(mecanum_mission.mission(), expect=mecanum_mission.EXPECT).check()
"""

from hilbench import (after_seconds, digital_is, drive_forward, strafe_right, turn_left,
                      wait_seconds)

ALL_FORWARD = {"front_left": "forward", "front_right": "forward",
               "back_left": "forward", "back_right": "forward"}
STRAFE_RIGHT = {"front_left": "forward", "front_right": "backward",
                "back_left": "backward", "back_right": "forward"}


def mission():
    """The mission steps, each with what the bench must see while it runs."""
    return [
        drive_forward(cm=30, speed=0.6, name="leave start box").expect(
            reason="distance_reached", wheels=ALL_FORWARD,
            commands={"port0": "positive", "port1": "positive",
                      "port2": "positive", "port3": "positive"}),
        strafe_right(cm=20, speed=0.5, name="cross to shelf").expect(
            reason="distance_reached", wheels=STRAFE_RIGHT),
        turn_left(degrees=90, speed=0.5, name="face shelf").expect(reason="angle_reached"),
        wait_seconds(0.2),
        drive_forward(speed=0.3, until=digital_is(0, True) | after_seconds(1.0),
                      name="creep to bumper").expect(reason="condition_met", wheels=ALL_FORWARD),
    ]


# Where the robot must end, relative to its start: 30 cm ahead, 20 cm to the right, facing left,
# then the creep of about 4 cm along the new heading (world +y). A healthy robot ends within
# 1 cm and 1 deg of that; the bundled wheel_order tolerances (2 cm, 2.5 deg per step) widened for
# five chained steps.
EXPECT = {
    "final_pose": {"x": "30 cm", "y": "-16 cm", "heading": "90 deg",
                   "position_tolerance": "3 cm", "heading_tolerance": "3 deg"},
    "odometry_error": {"position": "4 cm"},
}
