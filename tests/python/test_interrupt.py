"""Ctrl-C during a mission over a real link (a pty to a spawned hilemu): the bench brakes every
motor and waits for the firmware to report it, then KeyboardInterrupt reaches the caller."""
import signal
import subprocess
import sys
import time

CHILD = """
import sys
import hilbench
bench = hilbench.Bench(sys.argv[1] + "/robots/mecanum.yaml", sys.argv[1] + "/plants/mecanum.yaml",
                       link="pty")
print("running", flush=True)
try:
    bench.run(hilbench.drive_forward(speed=0.3, until=hilbench.after_seconds(30)))
except KeyboardInterrupt:
    print("stopped", flush=True)
    sys.exit(3)
print("not interrupted", flush=True)
"""


def test_ctrl_c_stops_the_run_and_raises_keyboard_interrupt(fixtures):
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(fixtures)], stdout=subprocess.PIPE,
                             text=True)
    try:
        assert child.stdout.readline().strip() == "running"
        time.sleep(2.0)  # hilemu is up and the robot drives
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        output, _ = child.communicate(timeout=10)
    finally:
        if child.poll() is None:
            child.kill()
    # The stop waits at most 0.5 s for the firmware's brake report; the rest is hilemu's exit.
    assert time.monotonic() - sent < 5.0
    assert child.returncode == 3, output
    assert output.strip() == "stopped"
