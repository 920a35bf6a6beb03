#!/usr/bin/env python3
"""A controller written in Python closing the loop on the plant at 200 Hz through Plant.step.

A PD law with gravity-free feedforward of the reference velocity, per joint, in the controller's
units (u = kp e + kd de/dt + kv dr/dt, volts), tracks the reference of a case file (default: Case 2,
point to point) sample by sample: read the encoder-quantized positions, compute the six voltages,
hold them for one 5 ms period (Plant.step(u, case.physics_steps_per_sample)). Prints the RMS and
maximum tracking error of every joint, and the same for the case's PID from the C++ core on the
same loop, for comparison; with --csv writes the time series.

Usage: custom_controller.py [CASE_YAML] [--csv FILE]
"""
import argparse
import csv
from pathlib import Path

import numpy as np

import armbench

KP = np.array([1.0, 1.5, 2.0, 2.0, 1.0, 1.0])          # V/mm (J1), V/deg
KD = np.array([0.01, 0.02, 0.03, 0.03, 0.01, 0.01])    # V s/mm, V s/deg
KV = np.array([0.02, 0.04, 0.05, 0.05, 0.03, 0.03])    # V s/mm, V s/deg: reference-velocity feedforward


class PythonPD:
    """u = kp e + kd (filtered) de/dt + kv dr/dt, clipped to +-10 V."""

    def __init__(self, dt):
        self.dt, self.prev_e, self.prev_r, self.de = dt, None, None, np.zeros(6)

    def update(self, ref, meas):
        e = ref - meas
        if self.prev_e is not None:
            self.de = 0.7 * self.de + 0.3 * (e - self.prev_e) / self.dt  # first-order filter on de/dt
        dr = np.zeros(6) if self.prev_r is None else (ref - self.prev_r) / self.dt
        self.prev_e, self.prev_r = e, ref
        return np.clip(KP * e + KD * self.de + KV * dr, -10.0, 10.0)


def close_loop(case, update):
    """The runner's loop: measure, command, hold one period. Returns (t, ref, measured) arrays."""
    plant = armbench.Plant(case.model, case.plant_options)
    ref = case.reference
    plant.reset(ref[0])
    measured = [plant.state().measured]
    for k in range(len(ref) - 1):
        u = update(k, ref[k], measured[-1])
        measured.append(plant.step(u, case.physics_steps_per_sample).measured)
    return case.t, ref, np.array(measured)


def report(name, ref, measured):
    e = ref - measured
    rms, worst = np.sqrt(np.mean(e ** 2, axis=0)), np.max(np.abs(e), axis=0)
    print(f"{name:10s} RMS " + " ".join(f"{v:8.4f}" for v in rms) + "   max " + " ".join(f"{v:8.4f}" for v in worst))
    return rms


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case", nargs="?", default=Path(__file__).resolve().parents[1] / "experiments" / "case2.yaml")
    ap.add_argument("--csv", help="write t, reference and measured of the Python controller here")
    a = ap.parse_args()
    case = armbench.Case(str(a.case))
    print(f"{case.name}: {len(case.reference)} samples at {case.control_rate_hz:g} Hz, "
          f"{case.physics_steps_per_sample} physics steps per sample")
    print("errors in mm (J1) and deg (J2..J6), J1..J6")
    pd_law = PythonPD(case.sample_period)
    t, ref, meas = close_loop(case, lambda k, r, m: pd_law.update(r, m))
    report("python_pd", ref, meas)
    pid = armbench.Controller("pid", case.controller_parameters("pid"), case.sample_period)
    _, _, meas_pid = close_loop(case, pid.update)
    report("core_pid", ref, meas_pid)
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["t_s"] + [f"J{j}_ref" for j in range(1, 7)] + [f"J{j}_meas" for j in range(1, 7)])
            for row in zip(t, ref, meas):
                w.writerow([row[0], *row[1], *row[2]])


if __name__ == "__main__":
    main()
