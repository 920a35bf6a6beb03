"""armbench: the RV-M1-on-a-slide testbed of SFRBFNC vs SOFC (Lian & Huang 2012) from Python.

The C++ library itself (armbench._core, pybind11), NumPy arrays in and out, controller units at the
boundary (J1 slide in mm, J2..J6 in degrees, volts, amperes):

    Model(urdf, actuators)        the robot; fk(q) -> tool point mm, ik(xyz) -> joints
    Plant(model, options)         Bullet + drive trains; reset(q0), step(volts, n) -> PlantState
    Controller(kind, parameters)  the controller core; update(k, ref, meas) -> volts,
                                  save_state() / load_state()
    Case(yaml)                    a case file, its reference and its controllers' parameters
    run(case_yaml, out, ...)      `armbench run` -> RunResult with pandas DataFrames
    Env(case_yaml, ...)           gymnasium-style environment over a case file
    export(run_dir, case, out)    results.mat and the fuzzy laws as .fis / .fll (`armbench export`)

Errors raise ConfigError, ParameterError, UsageError, OutputRefused or Unreachable with the
messages of the armbench CLI. Long calls (Plant.step, run) release the GIL.
"""
from ._core import (Case, ConfigError, Controller, Model, OutputRefused, ParameterError, Plant, PlantState,
                    Unreachable, UsageError, controller_kinds, export, __version__)
from ._paths import default_model_files, models_dir
from . import spaces
from .env import Env
from .results import RunResult, run


__all__ = ["Case", "ConfigError", "Controller", "Env", "Model", "OutputRefused", "ParameterError", "Plant",
           "PlantState", "RunResult", "Unreachable", "UsageError", "controller_kinds", "default_model_files", "export",
           "models_dir", "run", "spaces", "__version__"]
