#!/usr/bin/env python3
"""Plant.step from Python vs the same physics steps in one C++ call (issue 16: within 2x).

Both sides run in this process, side by side, on the same plant:
  per_call   N calls of plant.step(u, 10) from Python (the binding: NumPy in, PlantState out)
  cpp        one call of plant.step(u, 10 * N): the C++ loop of RobotPlant::step, no Python between steps
The ratio per_call / cpp-per-10-steps and the overhead per call (their difference) are printed,
the median of `--repetitions` rounds. A report, not a test: no bound is checked here.

Usage: bench_python_step.py [--calls N] [--repetitions R]   (PYTHONPATH=<build>/python)
"""
import argparse
import statistics
import time

import numpy as np

import armbench


def measure(plant, calls, steps=10):
    u = np.array([0.5, -0.5, 1.0, 0.3, 0.0, 0.0])
    plant.reset([0, 0, 30, -60, 0, 0])
    t0 = time.perf_counter()
    for _ in range(calls):
        plant.step(u, steps)
    per_call = (time.perf_counter() - t0) / calls
    plant.reset([0, 0, 30, -60, 0, 0])
    t0 = time.perf_counter()
    plant.step(u, steps * calls)
    cpp = (time.perf_counter() - t0) / calls
    return per_call, cpp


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
