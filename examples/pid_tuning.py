#!/usr/bin/env python3
"""Tune the shoulder's (J3) PID gains from Python against the simulated plant.

A 2-degree step on J3 (the arm at rest at J3 = 30, J4 = -60 deg), 1.5 s at 200 Hz, each candidate
a fresh armbench.Controller("pid", {...}) closing the loop through Plant.step (10 physics steps a
sample). Coordinate search over kp, ki, kd on a log grid minimising the integral of squared error
(ISE, deg^2 s). Prints the default gains' ISE, each improvement, and the tuned gains; with --csv
writes every evaluated candidate.

Usage: pid_tuning.py [--csv FILE]
"""
import argparse
import csv

import numpy as np

import armbench

JOINT = 2  # J3, the shoulder
Q0 = np.array([0.0, 0.0, 30.0, -60.0, 0.0, 0.0])
STEP_DEG = 2.0
SAMPLES = 300  # 1.5 s at 200 Hz


def ise(plant, gains):
    """Integral of the squared J3 error (deg^2 s) of the step response with gains (kp, ki, kd)."""
    kp, ki, kd = gains
    c = armbench.Controller("pid", {f"pid.kp[{JOINT}]": kp, f"pid.ki[{JOINT}]": ki, f"pid.kd[{JOINT}]": kd})
    ref = Q0.copy()
    ref[JOINT] += STEP_DEG
    plant.reset(Q0)
    measured, total = plant.state().measured, 0.0
    for k in range(SAMPLES):
        u = c.update(k, ref, measured)
        measured = plant.step(u, 10).measured
        total += (ref[JOINT] - measured[JOINT]) ** 2 * c.sample_period
    return total


def tune(plant, start, log):
    """Coordinate search: each gain in turn times 0.25 .. 4, keeping what lowers the ISE, 3 rounds."""
    best, best_cost = list(start), ise(plant, start)
    log.append((*best, best_cost))
    for _ in range(3):
        for i in range(3):
            for factor in (0.25, 0.5, 2.0, 4.0):
                trial = list(best)
                trial[i] *= factor
                cost = ise(plant, trial)
                log.append((*trial, cost))
                if cost < best_cost:
                    best, best_cost = trial, cost
                    print(f"  kp={best[0]:.4g} ki={best[1]:.4g} kd={best[2]:.4g}  ISE {best_cost:.5f} deg^2 s")
    return best, best_cost


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--csv", help="write every candidate (kp, ki, kd, ise) here")
    args = ap.parse_args()
    plant = armbench.Plant(armbench.Model())
    defaults = armbench.Controller("pid")
    start = [float(defaults.get(f"pid.{g}[{JOINT}]")) for g in ("kp", "ki", "kd")]
    log = []
    default_cost = ise(plant, start)
    print(f"default J3 gains kp={start[0]:g} ki={start[1]:g} kd={start[2]:g}: ISE {default_cost:.5f} deg^2 s")
    best, best_cost = tune(plant, start, log)
    print(f"tuned J3 gains kp={best[0]:.6g} ki={best[1]:.6g} kd={best[2]:.6g}: ISE {best_cost:.5f} deg^2 s "
          f"({default_cost / best_cost:.2f}x lower)")
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["kp", "ki", "kd", "ise_deg2s"])
            w.writerows(log)


if __name__ == "__main__":
    main()
