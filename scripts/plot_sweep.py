"""Figures and a summary of an `armbench sweep` output (called by `scripts/plot --sweep DIR`).

Reads   DIR/table.csv or DIR/table.csv.gz (src/sweep/sweep_table.hpp: point, the axis columns, case, controller, cycle,
        reported, channel, error_unit, max_abs_error, rms_error, control_tv_V, control_max_abs_V,
        class, error_swing_Hz, command_swing_Hz, status, error) and DIR/manifest.json ("columns").
        Only the rows of each controller's reported cycle (the paper's count) are used.
        A point's class for a controller is the worst over the joints J1..J5 (unstable, then
        oscillates, then tracks; J6, the roll axis held still, and the tool point X/Y/Z excluded).
Writes  DIR/figures/<case>_<what>.png (110 dpi) and .svg, and DIR/summary.csv:
        a sweep with two grid axes (robustness.yaml): heat maps over the two axes, one panel per
          controller side by side, of the J3 RMS, the J1 RMS (log colour scale, the same scale
          in every panel of a figure) and of the class; summary.csv: per case and controller the
          share of grid points in each class (and share_error_oscillates: the share where the
          error itself swings faster than 2 Hz on some joint) and the median and max J3 / J1 RMS;
        a sweep with random samples (montecarlo.yaml): per case the CDF of each channel's RMS, a
          curve per controller; summary.csv: per case and controller the share of plants that
          track (every joint J1..J5), oscillate or are unstable (and share_error_oscillates), the median and 90th
          percentile of each channel's RMS (J1..J6, X, Y, Z).
Uses    matplotlib (Agg), numpy, pandas.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

DPI = 110
RC = {"font.size": 9, "axes.titlesize": 9, "legend.fontsize": 8, "svg.hashsalt": "armbench", "svg.fonttype": "path"}
LABEL = {"sofc": "SOFC", "sfrbfnc": "SFRBFNC", "flc": "FLC", "pid": "PID", "hfnc": "HFNC"}
COLOUR = {"sofc": "tab:red", "sfrbfnc": "tab:blue", "flc": "tab:gray", "pid": "tab:green", "hfnc": "tab:purple"}
CLASSES = ["tracks", "oscillates", "unstable"]
CLASS_COLOURS = ["#4daf4a", "#ff9f1c", "#d62728"]
JOINTS = ["J1", "J2", "J3", "J4", "J5"]
OSCILLATION_HZ = 2.0  # src/sweep/classification.hpp kOscillationHz


def save(fig, out_dir, name):
    fig.savefig(os.path.join(out_dir, name + ".png"), dpi=DPI)
    fig.savefig(os.path.join(out_dir, name + ".svg"))
    plt.close(fig)


def reported_rows(table):
    t = table[table["reported"].astype(str).str.lower() == "true"].copy()
    return t


def point_classes(t, keys):
    """The worst class over J1..J5 per (keys..., case, controller), and whether the error itself
    swings faster than the class's 2 Hz on some joint (the error half of "oscillates")."""
    j = t[t["channel"].isin(JOINTS)].copy()
    j["rank"] = j["class"].map({c: i for i, c in enumerate(CLASSES)}).fillna(len(CLASSES) - 1)
    j["error_swings"] = j["error_swing_Hz"] > OSCILLATION_HZ
    worst = j.groupby(keys + ["case", "controller"]).agg(rank=("rank", "max"), error_swings=("error_swings", "max"))
    worst = worst.reset_index()
    worst["class"] = worst["rank"].map(dict(enumerate(CLASSES)))
    return worst


def class_shares(k, entry):
    for cl in CLASSES:
        entry["share_" + cl] = round(float((k["class"] == cl).mean()), 4)
    entry["share_error_oscillates"] = round(float(k["error_swings"].mean()), 4)


def heat_maps(t, axes, out_dir, summary):
    ax_x, ax_y = axes[0], axes[1]
    classes = point_classes(t, [ax_x, ax_y])
    for case in t["case"].unique():
        c = t[t["case"] == case]
        controllers = list(dict.fromkeys(c["controller"]))
        xs, ys = sorted(c[ax_x].unique()), sorted(c[ax_y].unique())
        for channel in ("J3", "J1"):
            rows = c[c["channel"] == channel]
            vals = rows["rms_error"].dropna()
            vals = vals[vals > 0]
            norm = mcolors.LogNorm(vmin=vals.min(), vmax=vals.max()) if len(vals) else None
            fig, axs = plt.subplots(1, len(controllers), figsize=(4.2 * len(controllers) + 1.2, 4.0), squeeze=False,
                                    constrained_layout=True)
            for ax, ctrl in zip(axs[0], controllers):
                grid = rows[rows["controller"] == ctrl].pivot_table(index=ax_y, columns=ax_x, values="rms_error")
                grid = grid.reindex(index=ys, columns=xs)
                im = ax.pcolormesh(np.arange(len(xs) + 1), np.arange(len(ys) + 1), grid.values, norm=norm,
                                   cmap="viridis", shading="flat")
                ticks(ax, xs, ys, ax_x, ax_y)
                ax.set_title("%s, %s: %s RMS (%s)" % (case, LABEL.get(ctrl, ctrl), channel, rows["error_unit"].iloc[0]))
            fig.colorbar(im, ax=axs[0].tolist(), label="RMS error (%s), log scale" % rows["error_unit"].iloc[0])
            save(fig, out_dir, "%s_%s_rms" % (case, channel))
        cmap = mcolors.ListedColormap(CLASS_COLOURS)
        fig, axs = plt.subplots(1, len(controllers), figsize=(4.2 * len(controllers) + 1.2, 4.0), squeeze=False,
                                constrained_layout=True)
        for ax, ctrl in zip(axs[0], controllers):
            k = classes[(classes["case"] == case) & (classes["controller"] == ctrl)]
            grid = k.pivot_table(index=ax_y, columns=ax_x, values="rank").reindex(index=ys, columns=xs)
            im = ax.pcolormesh(np.arange(len(xs) + 1), np.arange(len(ys) + 1), grid.values, cmap=cmap, vmin=-0.5,
                               vmax=2.5, shading="flat")
            ticks(ax, xs, ys, ax_x, ax_y)
            ax.set_title("%s, %s: class (worst of J1..J5)" % (case, LABEL.get(ctrl, ctrl)))
        bar = fig.colorbar(im, ax=axs[0].tolist(), ticks=[0, 1, 2])
        bar.ax.set_yticklabels(CLASSES)
        save(fig, out_dir, "%s_class" % case)
        for ctrl in controllers:
            k = classes[(classes["case"] == case) & (classes["controller"] == ctrl)]
            r = c[c["controller"] == ctrl]
            entry = {"case": case, "controller": ctrl, "points": len(k)}
            class_shares(k, entry)
            for channel in ("J3", "J1"):
                v = r[r["channel"] == channel]["rms_error"]
                entry["median_%s_rms" % channel] = round(float(v.median()), 6)
                entry["max_%s_rms" % channel] = round(float(v.max()), 6)
            summary.append(entry)


def ticks(ax, xs, ys, ax_x, ax_y):
    ax.set_xticks(np.arange(len(xs)) + 0.5)
    ax.set_xticklabels(["%.3g" % v for v in xs], rotation=60)
    ax.set_yticks(np.arange(len(ys)) + 0.5)
    ax.set_yticklabels(["%.3g" % v for v in ys])
    ax.set_xlabel(ax_x)
    ax.set_ylabel(ax_y)


def cdfs(t, out_dir, summary):
    classes = point_classes(t, ["point"])
    for case in t["case"].unique():
        c = t[t["case"] == case]
        controllers = list(dict.fromkeys(c["controller"]))
        channels = [ch for ch in ["J1", "J2", "J3", "J4", "J5", "X", "Y", "Z"] if ch in set(c["channel"])]
        cols = 4
        rows_n = (len(channels) + cols - 1) // cols
        fig, axs = plt.subplots(rows_n, cols, figsize=(12, 2.8 * rows_n), squeeze=False)
        for i, ch in enumerate(channels):
            ax = axs[i // cols][i % cols]
            for ctrl in controllers:
                v = np.sort(c[(c["controller"] == ctrl) & (c["channel"] == ch)]["rms_error"].dropna().values)
                if len(v):
                    ax.step(v, np.arange(1, len(v) + 1) / len(v), where="post", color=COLOUR.get(ctrl),
                            label=LABEL.get(ctrl, ctrl))
            ax.set_xscale("log")
            ax.set_title("%s %s RMS" % (case, ch))
            ax.set_xlabel("RMS error (%s)" % ("mm" if ch in ("J1", "X", "Y", "Z") else "deg"))
            ax.set_ylabel("fraction of plants")
            ax.grid(True, linewidth=0.3)
        for j in range(len(channels), rows_n * cols):
            axs[j // cols][j % cols].axis("off")
        axs[0][0].legend()
        fig.tight_layout()
        save(fig, out_dir, "%s_rms_cdf" % case)
        for ctrl in controllers:
            k = classes[(classes["case"] == case) & (classes["controller"] == ctrl)]
            entry = {"case": case, "controller": ctrl, "points": len(k)}
            class_shares(k, entry)
            for ch in ["J1", "J2", "J3", "J4", "J5", "J6"] + [a for a in "XYZ" if a in channels]:
                v = c[(c["controller"] == ctrl) & (c["channel"] == ch)]["rms_error"]
                entry["median_%s_rms" % ch] = round(float(v.median()), 6)
                entry["p90_%s_rms" % ch] = round(float(v.quantile(0.9)), 6)
            summary.append(entry)


def main(sweep_dir):
    plain = os.path.join(sweep_dir, "table.csv")
    table = pd.read_csv(plain if os.path.exists(plain) else plain + ".gz")
    with open(os.path.join(sweep_dir, "manifest.json")) as f:
        columns = json.load(f)["columns"]
    out_dir = os.path.join(sweep_dir, "figures")
    os.makedirs(out_dir, exist_ok=True)
    plt.rcParams.update(RC)
    t = reported_rows(table)
    summary = []
    if "point" in t and t["status"].ne("ok").any():
        print("plot: %d rows not ok (diverged or failed)" % int(t["status"].ne("ok").sum()), file=sys.stderr)
    grid_axes = [c for c in columns if c != "seed" and t[c].nunique() > 1 and pd.api.types.is_numeric_dtype(t[c])]
    if len(columns) == 2 and len(grid_axes) == 2:
        heat_maps(t, grid_axes, out_dir, summary)
    else:
        cdfs(t, out_dir, summary)
    pd.DataFrame(summary).to_csv(os.path.join(sweep_dir, "summary.csv"), index=False)
    print("plot: %d figures and summary.csv in %s" % (len(os.listdir(out_dir)) // 2, sweep_dir))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
