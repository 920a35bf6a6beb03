"""armbench.Env: a case file as a gymnasium-style environment, stepped at the case's control rate.

    env = armbench.Env("experiments/case2.yaml")                 # the agent commands the voltages
    env = armbench.Env("experiments/case2.yaml", controller="pid")  # residual: u = u_pid + action
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(action)

One step is one control sample of the case, exactly as the case runner runs it (experiment/
simulation_runner.cpp): the plant holds the command for the case's physics steps per sample. With
controller=NAME the case's controller of that name (its parameters, optionally its learned state)
computes u(k) from the same reference and measurement, and the action is added to it; a zero action
then reproduces `armbench run`'s trajectory. overrides ({KEY: value}, as `armbench run --set`) edit
the case before it is read.

observation  18 float64: measured joints (6, encoder-quantized, mm / deg), reference (6), error
             reference - measured (6)
action       6 command voltages (V), clipped to [-10, 10] (the card's D/A range)
reward       -(mean over joints of (error / error_scale)^2), error_scale 1 mm / 1 deg by default
terminated   the simulation left the joint ranges by far or went non-finite (the runner's divergence
             guard: |q| > 1e4 mm or deg)
truncated    the reference trajectory is over
info         {"k": sample, "t": time s, "command": the voltages applied, "state": PlantState}
Without gymnasium installed it follows gymnasium's Env API (reset/step/close/render, action_space,
observation_space, metadata, np_random); with gymnasium it is a gymnasium.Env and its spaces are
gymnasium Boxes, so gymnasium's wrappers and checkers take it as it is.
"""
from __future__ import annotations

import numpy as np

from . import _core
from .results import override_texts

try:  # gymnasium is optional: the same class, a gymnasium.Env when it is there
    import gymnasium as _gym

    _EnvBase = _gym.Env
    from gymnasium.spaces import Box
except ImportError:  # pragma: no cover - depends on the machine
    _EnvBase = object
    from .spaces import Box

_DIVERGED = 1e4  # mm or deg: experiment/simulation_runner.cpp's guard
_VOLTS = 10.0    # the PCI-8136 D/A range, models/rvm1_slide.actuators.yaml command_limit


class Env(_EnvBase):
    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, case_yaml, *, controller: str | None = None, initial_state: str | None = None,
                 actuators: str | None = None, overrides=None, error_scale=1.0):
        self.case = _core.Case(str(case_yaml), None if actuators is None else str(actuators),
                               override_texts(overrides))
        self.plant = _core.Plant(self.case.model, self.case.plant_options)
        self.controller = None
        if controller is not None:
            self.controller = _core.Controller(self.case.controller_kind(controller),
                                               self.case.controller_parameters(controller),
                                               self.case.sample_period)
            if initial_state is not None:
                self.controller.load_state(initial_state)
        self._reference = self.case.reference
        self._steps = int(self.case.physics_steps_per_sample)
        self._scale = np.broadcast_to(np.asarray(error_scale, dtype=np.float64), (6,)).copy()
        self.action_space = Box(-_VOLTS, _VOLTS, shape=(6,), dtype=np.float64)
        self.observation_space = Box(-np.inf, np.inf, shape=(18,), dtype=np.float64)
        self.np_random = np.random.default_rng()
        self._k = 0
        self._measured = np.zeros(6)

    @property
    def unwrapped(self):
        return self

    @property
    def num_samples(self) -> int:
        """Samples in one episode (the reference's length)."""
        return len(self._reference)

    def _observation(self):
        ref = self._reference[self._k]
        return np.concatenate([self._measured, ref, ref - self._measured])

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """At rest at the reference's first sample; the controller's dynamic state cleared (its
        learned state kept, as between learning cycles). Returns (observation, info)."""
        if seed is not None:
            self.np_random = np.random.default_rng(seed)
            self.action_space.seed(seed)
        self._k = 0
        self.plant.reset(self._reference[0])
        if self.controller is not None:
            self.controller.reset()
        state = self.plant.state()
        self._measured = np.asarray(state.measured)
        return self._observation(), {"k": 0, "t": 0.0, "state": state}

    def step(self, action):
        """Applies the command of sample k for one control period; returns (observation, reward,
        terminated, truncated, info) of sample k + 1."""
        if self._k >= self.num_samples - 1:
            raise RuntimeError("Env.step: the episode is over (truncated); call reset()")
        u = np.clip(np.asarray(action, dtype=np.float64).reshape(6), -_VOLTS, _VOLTS)
        if self.controller is not None:
            u = u + self.controller.update(self._k, self._reference[self._k], self._measured)
        state = self.plant.step(u, self._steps)
        self._k += 1
        self._measured = np.asarray(state.measured)
        obs = self._observation()
        error = obs[12:]
        terminated = bool(not np.all(np.isfinite(self._measured)) or np.any(np.abs(self._measured) > _DIVERGED))
        reward = float(-np.mean((error / self._scale) ** 2)) if not terminated else -np.inf
        truncated = self._k >= self.num_samples - 1
        info = {"k": self._k, "t": state.time, "command": u, "state": state}
        return obs, reward, terminated, truncated, info

    def render(self):
        """No live rendering: `armbench render` draws a recorded run (src/render)."""
        return None

    def close(self):
        pass
