"""armbench.Controller is the C++ core: bit-identical commands, learned state round trip, errors."""
import math
import subprocess

import numpy as np
import pytest

import armbench

SAMPLES = 1000


def python_trace(case_yaml, name, samples):
    """The loop of closed_loop_trace.cpp (and of experiment::run_cycle) in Python."""
    case = armbench.Case(str(case_yaml))
    plant = armbench.Plant(case.model, case.plant_options)
    controller = armbench.Controller(case.controller_kind(name), case.controller_parameters(name),
                                     case.sample_period)
    ref = case.reference
    plant.reset(ref[0])
    controller.reset()
    n = case.physics_steps_per_sample
    lines = []
    measured = plant.state().measured
    for k in range(min(samples, len(ref))):
        u = controller.update(k, ref[k], measured)
        lines.append(" ".join([str(k)] + [float(x).hex() for x in u]))
        measured = plant.step(u, n).measured
    return lines


def cpp_trace(trace_exe, case_yaml, name, samples):
    out = subprocess.run([str(trace_exe), str(case_yaml), name, str(samples)], check=True, capture_output=True,
                         text=True).stdout
    # %a and float.hex() spell the same double differently (0x1.8p+1 vs 0x1.8000000000000p+1):
    # compare the values they denote, bit for bit.
    return [" ".join([f.split()[0]] + [float.fromhex(x).hex() for x in f.split()[1:]]) for f in out.splitlines()]


@pytest.mark.parametrize("name", ["sfrbfnc", "sofc", "pid", "hfnc"])
def test_closed_loop_commands_bit_identical_to_cpp(source_dir, trace_exe, name):
    case = source_dir / "experiments" / "case2.yaml"  # 1001 samples
    py, cpp = python_trace(case, name, SAMPLES), cpp_trace(trace_exe, case, name, SAMPLES)
    assert len(py) == len(cpp) == SAMPLES
    first_difference = next((i for i, (a, b) in enumerate(zip(py, cpp)) if a != b), None)
    assert first_difference is None, f"sample {first_difference}: python {py[first_difference]} vs C++ " \
                                     f"{cpp[first_difference]}"
    # and the loop did something: the commands are not all zero
    assert any(float.fromhex(x) != 0.0 for line in py for x in line.split()[1:])


def test_learned_state_round_trip_reproduces_next_outputs():
    rng = np.random.default_rng(3)
    a = armbench.Controller("sfrbfnc")
    refs = rng.uniform(-5, 5, size=(400, 6))
    meas = refs + rng.normal(0, 0.5, size=(400, 6))
    for k in range(200):
        a.update(k, refs[k], meas[k])
    saved = a.save_state()
    b = armbench.Controller("sfrbfnc")
    b.load_state(saved)
    a.reset()
    b.reset()
    for k in range(200, 400):
        ua, ub = a.update(k - 200, refs[k], meas[k]), b.update(k - 200, refs[k], meas[k])
        assert np.array_equal(ua, ub), f"sample {k}"
    assert saved != armbench.Controller("sfrbfnc").save_state()  # it learned something


def test_parameters_by_key_reach_the_core():
    slow = armbench.Controller("pid", {"pid.kp": [1, 1, 1, 1, 1, 1], "pid.ki": 0.0, "pid.kd": 0.0})
    fast = armbench.Controller("pid", {"pid.kp": [3, 3, 3, 3, 3, 3], "pid.ki": 0.0, "pid.kd": 0.0})
    ref, meas = np.full(6, 1.0), np.zeros(6)
    assert np.allclose(fast.update(0, ref, meas), 3 * slow.update(0, ref, meas))
    assert fast.get("pid.kp") == "[3, 3, 3, 3, 3, 3]"
    assert armbench.Controller("sofc", {"safety.fault_action": "zero"}).get("safety.fault_action") == "zero"


def test_bad_parameter_names_key_value_and_bound():
    with pytest.raises(armbench.ParameterError, match=r"sofc\.gamma.*-1"):
        armbench.Controller("sofc", {"sofc.gamma": -1.0})
    with pytest.raises(armbench.ParameterError, match=r"no_such\.key"):
        armbench.Controller("sofc", {"no_such.key": 1.0})
    with pytest.raises(armbench.ParameterError, match=r"one of: flc, sofc"):
        armbench.Controller("fuzzy")
    with pytest.raises(ValueError, match="expected 6 values"):
        armbench.Controller("pid").update(0, np.zeros(5), np.zeros(6))


def test_nan_measurement_is_a_fault_not_an_exception():
    c = armbench.Controller("sfrbfnc")
    before = c.save_state()
    u = c.update(0, np.zeros(6), np.array([math.nan, 0, 0, 0, 0, 0]))
    assert np.all(np.isfinite(u))
    assert c.fault()["code"] != "none" and c.fault()["joint"] == 0
    assert c.save_state() == before  # nothing learned from a NaN


def test_malformed_state_text_raises():
    with pytest.raises(RuntimeError):
        armbench.Controller("sofc").load_state("not a learned state")
