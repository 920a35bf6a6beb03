"""armbench.Env: gymnasium's Env API over a case file, the runner's loop under a zero action."""
import numpy as np
import pandas as pd
import pytest

import armbench


@pytest.fixture(scope="module")
def case2(source_dir):
    return source_dir / "experiments" / "case2.yaml"


def test_api_shapes_and_episode_end(case2):
    env = armbench.Env(case2)
    obs, info = env.reset(seed=1)
    assert obs.shape == (18,) and env.observation_space.contains(obs) and info["k"] == 0
    assert env.action_space.shape == (6,) and env.action_space.contains(env.action_space.sample())
    steps, truncated, terminated = 0, False, False
    while not (truncated or terminated):
        obs, reward, terminated, truncated, info = env.step(np.zeros(6))
        steps += 1
        assert reward <= 0.0 and np.array_equal(obs[12:], obs[6:12] - obs[:6])
    assert truncated and not terminated and steps == env.num_samples - 1
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(6))
    obs2, info2 = env.reset()  # a new episode after the end
    assert info2["t"] == 0.0 and np.array_equal(obs2[6:12], env.case.reference[0])


def test_zero_action_with_the_case_controller_is_the_runner(case2, source_dir, tmp_path):
    """Residual mode with a zero action reproduces `armbench run` (PID learns nothing: no initial state)."""
    env = armbench.Env(case2, controller="pid", actuators=source_dir / "models" / "rvm1_slide.identified.actuators.yaml")
    obs, _ = env.reset()
    measured, commands = [obs[:6]], []
    truncated = False
    while not truncated:
        obs, _, terminated, truncated, info = env.step(np.zeros(6))
        assert not terminated
        measured.append(obs[:6])
        commands.append(info["command"])
    r = armbench.run(case2, tmp_path / "run", controllers=["pid"], initial_state=source_dir / "results" / "case1",
                     actuators=source_dir / "models" / "rvm1_slide.identified.actuators.yaml")
    ts = r.timeseries[("pid", 1)]
    meas_cols = [f"J{j}_meas_{'mm' if j == 1 else 'deg'}" for j in range(1, 7)]
    cmd_cols = [f"J{j}_u_V" for j in range(1, 7)]
    # the CSV holds 6 decimals: equal to them
    assert np.allclose(np.array(measured), ts[meas_cols].to_numpy(), atol=5e-7, rtol=0)
    assert np.allclose(np.array(commands), ts[cmd_cols].to_numpy()[:-1], atol=5e-7, rtol=0)


def test_a_good_action_earns_more_than_a_bad_one(case2):
    def episode_return(policy):
        env = armbench.Env(case2)
        obs, _ = env.reset()
        total, done = 0.0, False
        while not done:
            obs, reward, terminated, truncated, _ = env.step(policy(obs))
            total += reward
            done = terminated or truncated
        return total
    p_control = episode_return(lambda obs: np.clip(0.5 * obs[12:], -10, 10))
    push_away = episode_return(lambda obs: np.clip(-0.5 * obs[12:] + 1.0, -10, 10))
    assert p_control > push_away


def test_spaces_without_gymnasium_follow_its_interface():
    box = armbench.spaces.Box(-1.0, 1.0, shape=(3,), seed=0)
    a = box.sample()
    box.seed(0)
    assert np.array_equal(a, box.sample()) and box.contains(a) and not box.contains(np.array([2.0, 0, 0]))
    with pytest.raises(ValueError):
        armbench.spaces.Box(1.0, -1.0, shape=(2,))
