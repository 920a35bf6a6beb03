#!/usr/bin/python3
"""Runs scripts/plot on a results tree and checks that every figure exists as PNG and SVG.

Usage: check_plot_outputs.py PLOT_SCRIPT RESULTS_DIR

Exit 0 when scripts/plot exits 0, each expected figure is a readable PNG of a plausible size with
more than one colour and an SVG with text in it, the index names them, and the learning curves,
where SFRBFNC's curve equals SOFC's (the fake Case 1 makes them equal on J3), say so in the legend;
otherwise prints what is wrong and exits 1.
"""
import os
import subprocess
import sys

FIGURES = [
    "fig06_case1_J3_error_cycles",
    "fig07_case1_J3_sofc_vs_sfrbfnc",
    "fig08_case2_J1_sofc_vs_sfrbfnc",
    "fig09_case2_J2_sofc_vs_sfrbfnc",
    "fig10b_case3_square_paths",
    "fig10cd_case3_J4_J5_errors",
    "fig11_case3_xyz_errors",
    "learning_curves_case1",
]
EXPECTED = [n + ".png" for n in FIGURES]
SVG = [n + ".svg" for n in FIGURES]
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def identical_curves_are_told_apart(plot):
    """scripts/plot's Panel draws a curve equal to one already drawn dashed, with markers, and
    names the twin in its label (the Case 1 learning curves of SOFC and SFRBFNC are equal)."""
    import importlib.machinery
    import importlib.util

    loader = importlib.machinery.SourceFileLoader("armbench_plot", plot)
    spec = importlib.util.spec_from_loader("armbench_plot", loader)
    mod = importlib.util.module_from_spec(spec)
    loader.exec_module(mod)
    fig, ax = mod.plt.subplots()
    panel = mod.Panel(ax)
    first = panel.plot([1, 2, 3], [0.3, 0.2, 0.1], label="SOFC")[0]
    second = panel.plot([1, 2, 3], [0.3, 0.2, 0.1], label="SFRBFNC")[0]
    other = panel.plot([1, 2, 3], [0.3, 0.2, 0.2], label="HFNC")[0]
    mod.plt.close(fig)
    failures = []
    if second.get_label() != "SFRBFNC (identical to SOFC)" or second.get_linestyle() != "--" or \
            second.get_marker() in (None, "None", ""):
        failures.append("identical curve drawn as %r %r %r" % (second.get_label(), second.get_linestyle(),
                                                                  second.get_marker()))
    if first.get_linestyle() != "-" or other.get_label() != "HFNC":
        failures.append("a curve without a twin was changed: %r %r" % (first.get_linestyle(), other.get_label()))
    return failures


def main(argv):
    plot, results = argv[1], argv[2]
    figures = os.path.join(results, "figures")
    for name in EXPECTED + SVG:  # no stale files from an earlier run may pass the test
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
    for name in SVG:
        path = os.path.join(figures, name)
        if not os.path.isfile(path):
            failures.append("missing %s" % path)
            continue
        with open(path) as f:
            text = f.read()
        if "<svg" not in text or text.count("<path") < 50:
            failures.append("%s is not an SVG with drawn text and curves" % path)
    index = os.path.join(figures, "README.md")
    if not os.path.isfile(index):
        failures.append("missing %s" % index)
    else:
        with open(index) as f:
            text = f.read()
        failures += ["%s does not name %s" % (index, n) for n in EXPECTED + SVG if n not in text]
    failures += identical_curves_are_told_apart(plot)
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
