"""armbench.export(): results.mat as MATLAB / scipy read it, .fis / .fll files, the --out policy."""
import numpy as np
import pandas as pd
import pytest
import scipy.io

import armbench


@pytest.fixture(scope="module")
def exported(source_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("export") / "case2"
    files = armbench.export(source_dir / "results" / "case2", source_dir / "experiments" / "case2.yaml", out)
    return out, files


def test_files_written(exported):
    out, files = exported
    names = sorted(p.name for p in files)
    assert names[-1] == "sofc_J5.fll" and "results.mat" in names and "flc_J1.fis" in names
    assert not any(n.startswith("pid_") for n in names)  # a PID has no fuzzy law
    assert (out / "manifest.json").exists()


def test_mat_holds_the_run(exported, source_dir):
    out, _ = exported
    mat = scipy.io.loadmat(out / "results.mat", squeeze_me=True, struct_as_record=False)
    csv = pd.read_csv(source_dir / "results" / "case2" / "metrics.csv", float_precision="round_trip")
    assert np.array_equal(mat["metrics"].rms_error, csv["rms_error"].to_numpy())
    assert list(mat["metrics"].controller) == list(csv["controller"])
    ts = pd.read_csv(source_dir / "results" / "case2" / "timeseries_sofc_c1.csv", float_precision="round_trip")
    assert np.array_equal(mat["timeseries"].sofc_c1.J3_meas_deg, ts["J3_meas_deg"].to_numpy())
    text = (source_dir / "results" / "case2" / "learned_sofc.txt").read_text()
    assert mat["learned"].sofc == text
    # the learned state's first table, row by row, is rule_tables.sofc(:, :, 1)
    numbers = text.split("rule_table_J1 49")[1].split()[:49]
    assert np.array_equal(mat["rule_tables"].sofc[:, :, 0], np.array(numbers, dtype=float).reshape(7, 7))


def test_fis_is_a_sugeno_system(exported):
    out, _ = exported
    fis = (out / "sofc_J1.fis").read_text()
    assert "Type='sugeno'" in fis and "AndMethod='prod'" in fis and "DefuzzMethod='wtaver'" in fis
    assert fis.count("'constant'") == 49 and fis.count(" (1) : 1") == 49


def test_export_out_policy(exported, source_dir):
    out, _ = exported
    with pytest.raises(armbench.OutputRefused, match="force"):
        armbench.export(source_dir / "results" / "case2", source_dir / "experiments" / "case2.yaml", out)
    with pytest.raises(RuntimeError, match="not a run directory"):
        armbench.export(source_dir / "experiments", source_dir / "experiments" / "case2.yaml", out.parent / "x")
