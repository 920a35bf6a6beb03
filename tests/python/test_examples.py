"""The three scripts of examples/ run against the installed module and print what they claim."""
import csv
import os
import re
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest


@pytest.fixture(scope="module")
def examples():
    return Path(os.environ["ARMBENCH_EXAMPLES_DIR"])


def run_example(script, *args):
    out = subprocess.run([sys.executable, str(script), *map(str, args)], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return out.stdout


def test_pid_tuning_lowers_the_ise(examples, tmp_path):
    out = run_example(examples / "pid_tuning.py", "--csv", tmp_path / "candidates.csv")
    default = float(re.search(r"default J3 gains .*: ISE ([0-9.]+)", out).group(1))
    tuned = float(re.search(r"tuned J3 gains .*: ISE ([0-9.]+)", out).group(1))
    assert tuned < default
    rows = list(csv.DictReader(open(tmp_path / "candidates.csv")))
    assert len(rows) == 1 + 3 * 3 * 4  # the start, then 3 rounds x 3 gains x 4 factors
    assert min(float(r["ise_deg2s"]) for r in rows) == pytest.approx(tuned, rel=1e-4)


def test_compare_case2_prints_the_run_metrics_and_draws_the_figure(examples, source_dir, tmp_path):
    png, run_dir = tmp_path / "case2.png", tmp_path / "run"
    out = run_example(examples / "compare_case2.py", png, "--repo", source_dir, "--out", run_dir)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    m = pd.read_csv(run_dir / "metrics.csv")
    for j in range(1, 6):
        line = re.search(rf"^J{j}\s+([0-9.]+)\s+([0-9.]+)$", out, re.M)
        assert line, out
        for name, printed in zip(["sofc", "sfrbfnc"], line.groups()):
            row = m[(m.controller == name) & (m.channel == f"J{j}") & m.reported]
            assert float(printed) == pytest.approx(float(row.rms_error.iloc[0]), abs=5e-7)


def test_custom_python_controller_tracks_case2(examples, source_dir, tmp_path):
    out = run_example(examples / "custom_controller.py", source_dir / "experiments" / "case2.yaml",
                      "--csv", tmp_path / "pd.csv")
    assert "1001 samples at 200 Hz, 10 physics steps per sample" in out
    rms = [float(v) for v in re.search(r"^python_pd\s+RMS\s+([-0-9. ]+?)\s+max", out, re.M).group(1).split()]
    worst = [float(v) for v in re.search(r"^python_pd\s+RMS.*max\s+([-0-9. ]+)$", out, re.M).group(1).split()]
    # Measured on the committed model: RMS 0.98 mm, 0.70 / 0.81 / 0.65 / 2.14 deg, max 3.99 deg (J5),
    # while the reference moves J1 by 200-odd mm and J2..J5 by tens of degrees.
    assert len(rms) == 6 and max(rms) < 3.0 and max(worst) < 5.0
    series = pd.read_csv(tmp_path / "pd.csv")
    assert len(series) == 1001 and series["t_s"].iloc[-1] == pytest.approx(5.0)
