"""A differential-drive mission as a team writes it: drive out, turn right, drive on, turn back
and return part way, with a time limit on the whole run.

Run it with the bench: `pytest examples/python` (test_differential_mission.py).
"""

from hilbench import drive_backward, drive_forward, seq, timeout, turn_left, turn_right

BOTH_FORWARD = {"left": "forward", "right": "forward"}


def mission():
    """The mission steps, each with what the bench must see while it runs."""
    return [
        drive_forward(cm=40, speed=0.6, name="drive out").expect(
            reason="distance_reached", wheels=BOTH_FORWARD,
            commands={"port0": "positive", "port1": "positive"}),
        turn_right(degrees=90, speed=0.5, name="turn to lane").expect(
            reason="angle_reached", wheels={"left": "forward", "right": "backward"}),
        timeout(seq([drive_forward(cm=20, speed=0.6), turn_left(degrees=90, speed=0.5)],
                    name="down the lane"), 8.0).expect(reason="completed"),
        drive_backward(cm=10, speed=0.4, name="back off").expect(
            reason="distance_reached", wheels={"left": "backward", "right": "backward"}),
    ]


# 40 cm out, 20 cm to the right, facing the start direction again, then 10 cm back: the
# tolerances are those of the bundled wheel_order scenarios (2 cm, 2.5 deg) widened for four
# chained steps, each of which ends within about 1.2 cm and 1.1 deg.
EXPECT = {
    "final_pose": {"x": "30 cm", "y": "-20 cm", "heading": "0 deg",
                   "position_tolerance": "4 cm", "heading_tolerance": "4 deg"},
    "odometry_error": {"position": "4 cm"},
}
