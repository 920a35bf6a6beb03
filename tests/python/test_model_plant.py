"""armbench.Model and armbench.Plant: the CLI's kinematics, the plant's state in controller units."""
import subprocess

import numpy as np
import pytest

import armbench

Q = [100.0, 20.0, 30.0, -60.0, -20.0, 10.0]


def test_fk_matches_the_cli(armbench_exe):
    out = subprocess.run([str(armbench_exe), "fk"] + [str(q) for q in Q], check=True, capture_output=True,
                         text=True).stdout
    cli = np.array([float(x) for x in out.splitlines()[0].split()])
    assert np.allclose(armbench.Model().fk(Q), cli, atol=1e-6)  # the CLI prints 6 decimals


def test_ik_inverts_fk_and_matches_the_cli(armbench_exe):
    m = armbench.Model()
    q = m.ik([300, -240, 300])
    assert np.allclose(m.fk(q), [300, -240, 300], atol=1e-9)
    out = subprocess.run([str(armbench_exe), "ik", "300", "-240", "300", "--urdf", m.urdf], check=True,
                         capture_output=True, text=True).stdout
    assert np.allclose(q, [float(x) for x in out.splitlines()[0].split()], atol=1e-6)


def test_unreachable_has_the_cli_message(armbench_exe):
    urdf = armbench.Model().urdf
    cli = subprocess.run([str(armbench_exe), "ik", "5000", "0", "0", "--urdf", urdf], capture_output=True, text=True)
    assert cli.returncode == 1
    with pytest.raises(armbench.Unreachable) as e:
        armbench.Model().ik([5000, 0, 0])
    assert str(e.value) == cli.stderr.strip()


def test_bad_model_file_names_file_and_field(tmp_path):
    bad = tmp_path / "bad.actuators.yaml"
    bad.write_text("actuators: {J1: {}}\n")
    with pytest.raises(armbench.ConfigError, match="bad.actuators.yaml"):
        armbench.Model(actuators=str(bad))


def test_limits_are_in_controller_units():
    m = armbench.Model()
    assert m.lower[0] == pytest.approx(-500.0) and m.upper[0] == pytest.approx(500.0)  # mm
    assert m.upper[1] == pytest.approx(150.0)  # deg
    assert m.joint_names[0] == "slide"


def test_plant_step_returns_state_in_controller_units():
    plant = armbench.Plant(armbench.Model())
    q0 = np.array([0.0, 0.0, 30.0, -60.0, 0.0, 0.0])
    plant.reset(q0)
    s = plant.state()
    assert s.time == 0.0 and np.allclose(s.q, q0) and np.all(np.abs(s.measured - q0) <= 1.0 / plant.counts_per_unit)
    s = plant.step([0, 0, 3.0, 0, 0, 0], 20)  # 10 ms of +3 V on the shoulder: the current rises first
    assert s.time == pytest.approx(0.01) and s.current[2] > 0.0
    s = plant.step([0, 0, 3.0, 0, 0, 0], 180)  # then the link moves
    assert s.time == pytest.approx(0.1) and s.q[2] > 30.0 and s.qd[2] > 0.0
    # the encoder counts are the measured positions times counts per unit
    # (the encoder is on the motor shaft: measured differs from the link's q by the backlash and the
    # transmission's deflection)
    assert np.allclose(s.counts / plant.counts_per_unit, s.measured, atol=1e-9)


def test_plant_is_deterministic_and_independent_per_instance():
    def trajectory():
        p = armbench.Plant(armbench.Model(), {"encoder_noise_counts": 2.0, "noise_seed": 7})
        p.reset([0, 0, 30, -60, 0, 0])
        return np.array([p.step([1, -1, 2, 0.5, 0, 0], 10).measured for _ in range(50)])
    assert np.array_equal(trajectory(), trajectory())


def test_plant_options_by_key_and_errors():
    no_gravity = armbench.Plant(armbench.Model(), {"gravity": False})
    no_gravity.reset([0, 0, 30, -60, 0, 0])
    with_gravity = armbench.Plant(armbench.Model())
    with_gravity.reset([0, 0, 30, -60, 0, 0])
    assert not np.array_equal(no_gravity.step(np.zeros(6), 400).q, with_gravity.step(np.zeros(6), 400).q)
    with pytest.raises(armbench.ParameterError, match="physics_dt"):
        armbench.Plant(armbench.Model(), {"physics_dt": -1.0})
    with pytest.raises(ValueError):
        armbench.Plant(armbench.Model()).reset([0, 0, 500, 0, 0, 0])  # beyond the shoulder's limit
