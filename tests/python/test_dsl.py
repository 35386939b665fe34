"""The mission DSL from Python: the factories take the seed's keyword arguments and units, build
the C++ steps (same names as scenario files give them), and refuse bad arguments with the C++
DSL's words, naming the argument, the value and the valid range."""
import pydoc

import pytest

import hilbench
from hilbench import (after_cm, after_seconds, all_of, any_of, digital_is, drive_angle,
                      drive_forward, parallel, seq, strafe_right, then, timeout, turn_left,
                      wait_seconds, wait_until)


def test_steps_are_named_as_scenario_files_name_them():
    assert drive_forward(cm=30, speed=0.6).name == "drive_forward(cm=30, speed=0.6)"
    assert turn_left(degrees=90).name == "turn_left(degrees=90)"
    assert drive_forward(cm=30, name="leave box").name == "leave box"
    assert drive_angle(45, cm=10).kind == "drive_angle"
    assert wait_seconds(1.5).kind == "wait"


def test_conditions_combine_as_in_cpp():
    either = after_seconds(2) | digital_is(0, True)
    both = after_cm(10) & after_seconds(1)
    assert repr(either) == repr(any_of([after_seconds(2), digital_is(0, True)]))
    assert repr(both) == repr(all_of([after_cm(10), after_seconds(1)]))
    step = strafe_right(until=then(after_cm(5), after_seconds(1)))
    assert "until=" in step.name


# Six bad arguments and the message each must give: argument, value and valid range.
BAD_ARGUMENTS = [
    (lambda: drive_forward(cm=30, speed=1.5), ValueError,
     "drive_forward: speed= must be in (0, 1], got 1.5"),
    (lambda: drive_forward(cm=-5), ValueError, "drive_forward: cm= must be > 0, got -5"),
    (lambda: turn_left(), ValueError, "turn_left: give degrees= or until="),
    (lambda: wait_seconds(-1), ValueError, "expected a finite value >= 0, got -1"),
    (lambda: drive_forward(cm="30"), TypeError, "cm"),
    (lambda: timeout(drive_forward(cm=10), -1), ValueError, "seconds must be > 0"),
]


@pytest.mark.parametrize("build,error,words", BAD_ARGUMENTS)
def test_bad_arguments_raise_with_the_cpp_words(build, error, words):
    with pytest.raises(error) as raised:
        build()
    assert words in str(raised.value)


def test_expectations_on_a_composite_child_are_refused_not_dropped():
    with pytest.raises(ValueError, match="judged per mission step"):
        seq([drive_forward(cm=10).expect(reason="distance_reached")])
    with pytest.raises(ValueError, match="parallel: needs at least one step"):
        parallel([])


def test_help_shows_arguments_and_units():
    text = pydoc.render_doc(hilbench.drive_forward, renderer=pydoc.plaintext)
    for words in ("cm: Optional[float] = None", "speed: float = 1.0", "heading_deg",
                  "distance along the travel direction, cm", "fraction of the robot's max speed",
                  "degrees counter-clockwise"):
        assert words in text, text
    assert wait_until(after_seconds(1), name="pause").name == "pause"
