#!/usr/bin/python3
"""Runs scripts/plot on a results tree and checks that every figure file exists and is a PNG.

Usage: check_plot_outputs.py PLOT_SCRIPT RESULTS_DIR

Exit 0 when scripts/plot exits 0 and each expected figure is a readable PNG of a plausible
size with more than one colour; otherwise prints what is wrong and exits 1.
"""
import os
import subprocess
import sys

EXPECTED = [
    "fig06_case1_J3_error_cycles.png",
    "fig07_case1_J3_sofc_vs_sfrbfnc.png",
    "fig08_case2_J1_sofc_vs_sfrbfnc.png",
    "fig09_case2_J2_sofc_vs_sfrbfnc.png",
    "fig10cd_case3_J4_J5_errors.png",
    "fig11_case3_xyz_errors.png",
    "learning_curves_case1.png",
]
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def main(argv):
    plot, results = argv[1], argv[2]
    figures = os.path.join(results, "figures")
    for name in EXPECTED:  # no stale files from an earlier run may pass the test
        if os.path.exists(os.path.join(figures, name)):
            os.remove(os.path.join(figures, name))
    proc = subprocess.run(["/usr/bin/python3", plot, results], capture_output=True, text=True)
    sys.stdout.write(proc.stdout)
    sys.stderr.write(proc.stderr)
    failures = []
    if proc.returncode != 0:
        failures.append("scripts/plot exited with %d" % proc.returncode)
    import matplotlib.image as mpimg  # after the run: only used to decode the PNGs

    for name in EXPECTED:
        path = os.path.join(figures, name)
        if not os.path.isfile(path):
            failures.append("missing %s" % path)
            continue
        with open(path, "rb") as f:
            if f.read(8) != PNG_SIGNATURE:
                failures.append("%s is not a PNG" % path)
                continue
        img = mpimg.imread(path)
        if img.shape[0] < 200 or img.shape[1] < 300:
            failures.append("%s is only %dx%d pixels" % (path, img.shape[1], img.shape[0]))
        if img.reshape(-1, img.shape[-1]).std(axis=0).max() == 0:
            failures.append("%s is a single colour" % path)
    if not os.path.isfile(os.path.join(figures, "README.md")):
        failures.append("missing %s" % os.path.join(figures, "README.md"))
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
