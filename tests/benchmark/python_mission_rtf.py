#!/usr/bin/python3
"""Real-time factor of fixtures/perf/mecanum_10s run as a Python mission and as `hilbench run`,
side by side in one run (a benchmark, not a test; docs/python.md).

Both run the same mission in process and are timed alike: `hilbench run` prints each run's wall
time on its progress line, and Result.wall_time_s is the same measure of the Python run (the
run itself, with the Python mission's signal checks, and its trace hash). The whole Bench.run()
call, which also loads the robot, plant and map files and builds the Result, is printed beside
it. The runs alternate so machine load hits both alike; the medians are compared.

usage: PYTHONPATH=build/release/python tests/benchmark/python_mission_rtf.py [REPEATS]
       (from the repository root; default 5 repeats)
"""
import os
import re
import statistics
import subprocess
import sys
import time

from hilbench import Bench, after_seconds, drive_backward, drive_forward, strafe_left, strafe_right

SIMULATED_S = 10.0  # the mission's four 2.5 s steps
PROGRESS = re.compile(r"\] PASS mecanum_10s\s+([0-9.]+) s")


def python_mission():
    return [factory(speed=0.6, until=after_seconds(2.5))
            for factory in (drive_forward, strafe_left, drive_backward, strafe_right)]


def python_wall_s():
    bench = Bench("fixtures/robots/mecanum.yaml", "fixtures/plants/mecanum.yaml",
                  map="fixtures/maps/open_floor.yaml", emulator={"seed": 1}, max_duration="12 s")
    started = time.perf_counter()
    result = bench.run(python_mission(), name="mecanum_10s")
    call = time.perf_counter() - started
    if not result.passed:
        sys.exit(f"the Python mission failed: {result.explanation}")
    return result.wall_time_s, call


def hilbench_wall_s():
    done = subprocess.run(["build/release/bin/hilbench", "run", "fixtures/perf/mecanum_10s.yaml"],
                          capture_output=True, text=True, check=False)
    match = PROGRESS.search(done.stdout)
    if done.returncode != 0 or not match:
        sys.exit(f"hilbench run failed ({done.returncode}):\n{done.stdout}{done.stderr}")
    return float(match.group(1))


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    python, calls, native = [], [], []
    for i in range(repeats):
        run, call = python_wall_s()
        python.append(run)
        calls.append(call)
        native.append(hilbench_wall_s())
        print(f"[{i + 1}/{repeats}] python {SIMULATED_S / run:6.1f}x (whole call "
              f"{SIMULATED_S / call:6.1f}x)  hilbench run {SIMULATED_S / native[-1]:6.1f}x", flush=True)
    rtf_python = SIMULATED_S / statistics.median(python)
    rtf_call = SIMULATED_S / statistics.median(calls)
    rtf_native = SIMULATED_S / statistics.median(native)
    print(f"median real-time factor: python mission {rtf_python:.1f}x (whole call {rtf_call:.1f}x), "
          f"hilbench run {rtf_native:.1f}x, python/native {rtf_python / rtf_native:.3f} "
          f"(load {os.getloadavg()[0]:.1f})")


if __name__ == "__main__":
    main()
