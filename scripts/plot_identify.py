"""Figures of an `armbench identify` output directory (called by `scripts/plot --identify DIR`).

Reads   DIR/history.csv (evaluation,phase,combination,objective,best_so_far,...) and
        DIR/fit_series_<n>.csv (t,<ch>_recorded,<ch>_before,<ch>_after per channel).
Writes  DIR/objective_history.png (every evaluation and the best so far, log scale) and
        DIR/fit_series_<n>.png (per channel: recorded, the starting model, the identified model).
Uses    matplotlib with the Agg backend (no display), numpy.
"""
import csv
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DPI = 110


def read_columns(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    return {name: [r[i] for r in data] for i, name in enumerate(header)}


def objective_history(out_dir):
    cols = read_columns(os.path.join(out_dir, "history.csv"))
    n = np.array([int(v) for v in cols["evaluation"]])
    obj = np.array([float(v) for v in cols["objective"]])
    best = np.array([float(v) for v in cols["best_so_far"]])
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.semilogy(n, obj, ".", color="tab:gray", markersize=3, label="evaluation")
    ax.semilogy(n, best, "-", color="tab:red", label="best so far")
    ax.set_xlabel("evaluation (design batch, then each local run)")
    ax.set_ylabel("objective (sum of squared residuals)")
    ax.legend(fontsize=8)
    ax.set_title("Identification: objective history")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "objective_history.png"), dpi=DPI)
    plt.close(fig)


def fit_series(path):
    cols = read_columns(path)
    t = np.array([float(v) for v in cols["t"]])
    channels = [c[: -len("_recorded")] for c in cols if c.endswith("_recorded")]
    fig, axes = plt.subplots(len(channels), 1, figsize=(7, 2.2 * len(channels)), sharex=True, squeeze=False)
    for ax, ch in zip(axes[:, 0], channels):
        for suffix, style in (("_recorded", dict(color="black", lw=1.2, label="recorded")),
                              ("_before", dict(color="tab:gray", lw=0.9, ls="--", label="starting model")),
                              ("_after", dict(color="tab:red", lw=0.9, label="identified model"))):
            ax.plot(t, [float(v) for v in cols[ch + suffix]], **style)
        ax.set_ylabel(ch)
    axes[0, 0].legend(fontsize=8)
    axes[-1, 0].set_xlabel("t (s)")
    fig.suptitle("Identification: fitted time series (%s)" % os.path.basename(path))
    fig.tight_layout()
    fig.savefig(path[: -len(".csv")] + ".png", dpi=DPI)
    plt.close(fig)


def main(out_dir):
    if not os.path.isfile(os.path.join(out_dir, "history.csv")):
        print("plot: error: %s is not an identify output (no history.csv)" % out_dir, file=sys.stderr)
        return 2
    plt.rcParams.update({"font.size": 9})
    objective_history(out_dir)
    series = sorted(glob.glob(os.path.join(out_dir, "fit_series_*.csv")))
    for path in series:
        fit_series(path)
    print("plot: %d figures in %s" % (1 + len(series), out_dir))
    return 0
