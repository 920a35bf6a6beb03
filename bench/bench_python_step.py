#!/usr/bin/env python3
"""Plant.step from Python vs the same physics steps in one C++ call (issue 16: within 2x).

Both sides run in this process, side by side, on the same plant:
  per_call   N calls of plant.step(u, 10) from Python (the binding: NumPy in, PlantState out)
  cpp        one call of plant.step(u, 10 * N): the C++ loop of RobotPlant::step, no Python between steps
interleaved in blocks of 50 calls, CPU time (time.process_time, so that other processes on the
machine count less). The ratio per_call / cpp-per-10-steps and the overhead per call (their
difference) are printed, the median of `--repetitions` rounds. A report, not a test: no bound is
checked here.

Usage: bench_python_step.py [--calls N] [--repetitions R]   (PYTHONPATH=<build>/python)
"""
import argparse
import statistics
import time

import numpy as np

import armbench


def measure(plant, calls, steps=10, block=50):
    """CPU seconds per call of both sides, interleaved in blocks of `block` calls (each side from
    the same reset state), so that load on the machine hits both alike."""
    u = np.array([0.5, -0.5, 1.0, 0.3, 0.0, 0.0])
    q0 = [0, 0, 30, -60, 0, 0]
    py = cpp = 0.0
    for _ in range(max(1, calls // block)):
        plant.reset(q0)
        t0 = time.process_time()
        for _ in range(block):
            plant.step(u, steps)
        py += time.process_time() - t0
        plant.reset(q0)
        t0 = time.process_time()
        plant.step(u, steps * block)
        cpp += time.process_time() - t0
    n = max(1, calls // block) * block
    return py / n, cpp / n


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--calls", type=int, default=2000)
    ap.add_argument("--repetitions", type=int, default=5)
    a = ap.parse_args()
    plant = armbench.Plant(armbench.Model())
    rounds = [measure(plant, a.calls) for _ in range(a.repetitions)]
    ratios = [p / c for p, c in rounds]
    per_call = statistics.median(p for p, _ in rounds)
    cpp = statistics.median(c for _, c in rounds)
    print(f"python Plant.step(u, 10): {per_call * 1e6:.2f} us/call; C++ 10 steps: {cpp * 1e6:.2f} us")
    print(f"overhead per call: {(per_call - cpp) * 1e6:.2f} us; ratio python/C++: median "
          f"{statistics.median(ratios):.3f} (min {min(ratios):.3f}, max {max(ratios):.3f}) over {a.repetitions} rounds")


if __name__ == "__main__":
    main()
