#!/usr/bin/env python3
"""SOFC vs SFRBFNC on the paper's Case 2, run from Python and plotted with matplotlib.

Runs experiments/case2.yaml for the two controllers as `armbench run` would (from the committed
Case 1 learned states in results/case1, on the identified drive-train model, as results/ is made),
prints the RMS error of J1..J5 for both, and draws the tracking error of each joint against time.

Usage: compare_case2.py OUT_PNG [--repo DIR] [--out RUN_DIR]
"""
import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import armbench  # noqa: E402

CONTROLLERS = ["sofc", "sfrbfnc"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("png", help="the figure to write")
    ap.add_argument("--repo", default=Path(__file__).resolve().parents[1], type=Path,
                    help="the armbench source tree (experiments/, models/, results/)")
    ap.add_argument("--out", help="keep the run's output directory here (default: a temporary one)")
    a = ap.parse_args()
    r = armbench.run(a.repo / "experiments" / "case2.yaml", a.out, controllers=CONTROLLERS,
                     initial_state=a.repo / "results" / "case1",
                     actuators=a.repo / "models" / "rvm1_slide.identified.actuators.yaml")
    m = r.reported_metrics()
    table = m[m["channel"].isin(["J1", "J2", "J3", "J4", "J5"])].pivot(index="channel", columns="controller",
                                                                      values="rms_error")
    print("RMS error (mm for J1, deg for J2..J5)")
    print(table[CONTROLLERS].to_string(float_format=lambda v: f"{v:.6f}"))

    fig, axes = plt.subplots(5, 1, sharex=True, figsize=(7, 9))
    for j, ax in enumerate(axes, start=1):
        for name in CONTROLLERS:
            ts = r.timeseries[(name, 1)]
            err = [c for c in ts.columns if c.startswith(f"J{j}_err_")][0]
            ax.plot(ts["t_s"], ts[err], label=name.upper())
        ax.set_ylabel(f"J{j} error ({'mm' if j == 1 else 'deg'})")
        ax.grid(True, alpha=0.3)
    axes[0].legend()
    axes[0].set_title("Case 2: point to point, SOFC vs SFRBFNC")
    axes[-1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(a.png, dpi=100)
    print(f"wrote {a.png}")


if __name__ == "__main__":
    main()
