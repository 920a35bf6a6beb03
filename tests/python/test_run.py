"""armbench.run() is `armbench run`: same metrics file, same --out policy, same error messages."""
import subprocess

import pandas as pd
import pytest

import armbench


def cli_run(exe, *args):
    return subprocess.run([str(exe), "run", *map(str, args), "--quiet", "--no-render"], capture_output=True,
                          text=True)


@pytest.fixture(scope="module")
def case2_inputs(source_dir):
    """Case 2 from the committed Case 1 learned states, on the identified model (as results/ is made)."""
    return dict(case=source_dir / "experiments" / "case2.yaml", initial_state=source_dir / "results" / "case1",
                actuators=source_dir / "models" / "rvm1_slide.identified.actuators.yaml")


def test_case2_metrics_identical_to_the_cli(armbench_exe, case2_inputs, tmp_path):
    i = case2_inputs
    cli = cli_run(armbench_exe, i["case"], "--out", tmp_path / "cli", "--initial-state", i["initial_state"],
                  "--actuators", i["actuators"], "--controllers", "sofc,sfrbfnc,pid")
    assert cli.returncode == 0, cli.stderr
    r = armbench.run(i["case"], tmp_path / "py", controllers=["sofc", "sfrbfnc", "pid"],
                     initial_state=i["initial_state"], actuators=i["actuators"])
    assert (tmp_path / "py" / "metrics.csv").read_bytes() == (tmp_path / "cli" / "metrics.csv").read_bytes()
    for name in ["sofc", "sfrbfnc", "pid"]:
        assert (tmp_path / "py" / f"timeseries_{name}_c1.csv").read_bytes() == \
            (tmp_path / "cli" / f"timeseries_{name}_c1.csv").read_bytes()
        assert r.learned_state[name] == (tmp_path / "cli" / f"learned_{name}.txt").read_text()
    pd.testing.assert_frame_equal(r.metrics, pd.read_csv(tmp_path / "cli" / "metrics.csv"))
    assert r.dir == tmp_path / "py" and r.case == "case2"
    assert sorted(r.timeseries) == [("pid", 1), ("sfrbfnc", 1), ("sofc", 1)]
    ts = r.timeseries[("sofc", 1)]
    assert len(ts) == 1001 and "t_s" in ts.columns
    assert set(r.reported_metrics()["controller"]) == {"sofc", "sfrbfnc", "pid"}


def test_without_out_nothing_is_left(case2_inputs):
    i = case2_inputs
    r = armbench.run(i["case"], controllers=["pid"], initial_state=i["initial_state"], actuators=i["actuators"])
    assert r.dir is None and len(r.metrics) == 9 and r.timeseries[("pid", 1)].shape[0] > 0  # J1..J6, X, Y, Z


def test_out_policy_refuses_a_directory_of_the_user(case2_inputs, tmp_path):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("my notes")
    with pytest.raises(armbench.OutputRefused, match="mine"):
        armbench.run(case2_inputs["case"], mine, controllers=["pid"], initial_state=case2_inputs["initial_state"])
    assert [p.name for p in mine.iterdir()] == ["notes.txt"] and (mine / "notes.txt").read_text() == "my notes"


def test_a_previous_run_is_replaced_only_with_force(case2_inputs, tmp_path):
    i = case2_inputs
    kw = dict(controllers=["pid"], initial_state=i["initial_state"], actuators=i["actuators"])
    armbench.run(i["case"], tmp_path / "r", **kw)
    with pytest.raises(armbench.OutputRefused, match="force"):
        armbench.run(i["case"], tmp_path / "r", **kw)
    assert armbench.run(i["case"], tmp_path / "r", force=True, **kw).dir == tmp_path / "r"


def test_bad_case_file_has_the_cli_message(armbench_exe, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("case: bad\ncontrol_rate_hz: -5\n")
    cli = cli_run(armbench_exe, bad, "--out", tmp_path / "out_cli")
    assert cli.returncode == 2
    with pytest.raises(armbench.ConfigError) as e:
        armbench.run(bad, tmp_path / "out_py")
    assert cli.stderr.strip() == "armbench: error: " + str(e.value)
    assert not (tmp_path / "out_py").exists()


def test_usage_errors(case2_inputs, tmp_path):
    with pytest.raises(armbench.UsageError, match="cycles"):
        armbench.run(case2_inputs["case"], tmp_path / "x", cycles=0)
    with pytest.raises(armbench.ConfigError, match="nosuch"):
        armbench.run(case2_inputs["case"], tmp_path / "y", controllers=["nosuch"],
                     initial_state=case2_inputs["initial_state"])


def test_overrides_are_the_clis_set(armbench_exe, case2_inputs, tmp_path):
    i = case2_inputs
    common = dict(controllers=["sofc"], initial_state=i["initial_state"], actuators=i["actuators"])
    cli = cli_run(armbench_exe, i["case"], "--out", tmp_path / "cli", "--controllers", "sofc", "--initial-state",
                  i["initial_state"], "--actuators", i["actuators"], "--set", "controllers.sofc.gamma=0.35",
                  "--set", "plant.friction=false")
    assert cli.returncode == 0, cli.stderr
    r = armbench.run(i["case"], tmp_path / "py", overrides={"controllers.sofc.gamma": 0.35, "plant.friction": False},
                     **common)
    assert (tmp_path / "py" / "metrics.csv").read_bytes() == (tmp_path / "cli" / "metrics.csv").read_bytes()
    plain = armbench.run(i["case"], **common)
    assert not r.metrics["rms_error"].equals(plain.metrics["rms_error"])  # the overrides changed the run
    bad = cli_run(armbench_exe, i["case"], "--out", tmp_path / "bad", "--set", "controllers.sofc.gamma=-1")
    with pytest.raises(armbench.ConfigError) as e:
        armbench.run(i["case"], tmp_path / "bad_py", overrides=["controllers.sofc.gamma=-1"])
    assert bad.returncode == 2 and bad.stderr.strip() == "armbench: error: " + str(e.value)
