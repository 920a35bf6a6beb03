#!/usr/bin/python3
"""Writes a tiny synthetic results/ tree in the shared-design formats, for the tests of
scripts/plot and `armbench render`.

Usage: make_fake_results.py OUT_DIR

OUT_DIR/case1: sofc cycles 1..5, sfrbfnc cycles 1..2, pid cycle 1 (joint space, no X/Y/Z)
OUT_DIR/case2, case3: sofc and sfrbfnc cycle 1 with X/Y/Z columns (case3: a 100 mm square in
the plane y = -400 mm). Each case has a metrics.csv computed from its own time series.
Deterministic: the same bytes every run. 1 s of data at 200 Hz per file, so it is small.
"""
import math
import os
import shutil
import sys

JOINTS = ["J%d" % i for i in range(1, 7)]
UNIT = {"J1": "mm", "J2": "deg", "J3": "deg", "J4": "deg", "J5": "deg", "J6": "deg"}
# The paper's reported cycle per controller (metrics.csv "reported"); 1 for the others.
REPORTED = {"sofc": 5, "sfrbfnc": 2}
RATE = 200
N = 200


def header(cartesian):
    h = ["t_s"]
    for j in JOINTS:
        h += ["%s_%s_%s" % (j, q, UNIT[j]) for q in ("ref", "meas", "err")]
        h += ["%s_%s_V" % (j, q) for q in ("u", "u_fuzzy", "u_net")]
    if cartesian:
        h += ["%s_%s_mm" % (a, s) for a in "XYZ" for s in ("ref", "meas", "err")]
    return h


def square_point(f):
    """Tool reference on the square x 300..400, z 350..450 mm, y = -400 mm, f in [0, 1]."""
    corners = [(300.0, 450.0), (400.0, 450.0), (400.0, 350.0), (300.0, 350.0), (300.0, 450.0)]
    s = min(f * 4.0, 3.999999)
    side = int(s)
    g = s - side
    (x0, z0), (x1, z1) = corners[side], corners[side + 1]
    return x0 + (x1 - x0) * g, -400.0, z0 + (z1 - z0) * g


def write_case(out, case, runs, cartesian):
    d = os.path.join(out, case)
    os.makedirs(d)
    metrics = ["case,controller,cycle,reported,channel,error_unit,max_abs_error,rms_error,control_tv_V,control_max_abs_V"]
    for controller, cycle, scale in runs:
        rows = []
        errs = {k: [] for k in JOINTS + ["X", "Y", "Z"]}
        us = {k: [] for k in JOINTS}
        for k in range(N):
            t = k / RATE
            f = k / (N - 1)
            q = [100.0 * f, 30.0 * math.sin(2 * math.pi * f), 40.0 + 15.0 * f, -10.0 - 10.0 * f, -30.0 + 5.0 * f, 0.0]
            row = ["%.6f" % t]
            for i, j in enumerate(JOINTS):
                e = scale * 0.05 * math.sin(2 * math.pi * 3 * f + i)
                u = 0.8 * math.sin(2 * math.pi * f + i) + scale * 0.1 * math.sin(40 * f)
                row += ["%.6f" % v for v in (q[i], q[i] - e, e, u, 0.8 * u, 0.2 * u)]
                errs[j].append(e)
                us[j].append(u)
            if cartesian:
                if case == "case3":
                    ref = square_point(f)
                else:
                    ref = (300.0 + 200.0 * f, -240.0 - 240.0 * f, 300.0 + 270.0 * f)
                for a, r in zip("XYZ", ref):
                    e = scale * 0.2 * math.cos(2 * math.pi * 2 * f + ord(a))
                    row += ["%.6f" % v for v in (r, r - e, e)]
                    errs[a].append(e)
            rows.append(",".join(row))
        name = "timeseries_%s_c%d.csv" % (controller, cycle)
        with open(os.path.join(d, name), "w") as fh:
            fh.write(",".join(header(cartesian)) + "\n" + "\n".join(rows) + "\n")
        for ch in JOINTS + (["X", "Y", "Z"] if cartesian else []):
            e = errs[ch]
            unit = "mm" if ch in ("J1", "X", "Y", "Z") else "deg"
            mx = max(abs(v) for v in e)
            rms = math.sqrt(sum(v * v for v in e) / len(e))
            if ch in us:
                u = us[ch]
                tv = "%.6f" % sum(abs(u[i] - u[i - 1]) for i in range(1, len(u)))
                umax = "%.6f" % max(abs(v) for v in u)
            else:
                tv, umax = "", ""
            reported = "true" if cycle == (REPORTED.get(controller, 1) if case == "case1" else 1) else "false"
            metrics.append("%s,%s,%d,%s,%s,%s,%.6f,%.6f,%s,%s" % (case, controller, cycle, reported, ch, unit, mx, rms,
                                                              tv, umax))
    with open(os.path.join(d, "metrics.csv"), "w") as fh:
        fh.write("\n".join(metrics) + "\n")


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    out = argv[1]
    if os.path.exists(out):
        shutil.rmtree(out)
    os.makedirs(out)
    case1 = [("sofc", c, 1.0 / c) for c in range(1, 6)] + [("sfrbfnc", c, 0.3 / c) for c in (1, 2)] + [("pid", 1, 2.0)]
    write_case(out, "case1", case1, cartesian=False)
    write_case(out, "case2", [("sofc", 1, 1.0), ("sfrbfnc", 1, 0.3)], cartesian=True)
    write_case(out, "case3", [("sofc", 1, 1.0), ("sfrbfnc", 1, 0.3)], cartesian=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
