"""armbench.run(): `armbench run` from Python, its results as pandas DataFrames.

The run itself is the C++ case runner (armbench._core.run_case: same numbers, same files, same
--out policy as the CLI); this module only loads what it wrote: metrics.csv, the time series
timeseries_<controller>_c<cycle>.csv and the learned states learned_<controller>.txt.
"""
from __future__ import annotations

import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Optional, Sequence

import pandas as pd

from . import _core


@dataclass
class RunResult:
    """What a run wrote, loaded.

    case         the case name
    dir          the output directory (None when run() wrote to a temporary one and removed it)
    metrics      metrics.csv: one row per controller x cycle x channel (results/DATA.md)
    timeseries   {(controller, cycle): DataFrame of timeseries_<controller>_c<cycle>.csv}
    learned_state  {controller: text of learned_<controller>.txt} (Controller.load_state reads it)
    reported_cycles  {controller: the cycle the paper's comparison reports}
    """

    case: str
    dir: Optional[Path]
    metrics: pd.DataFrame
    timeseries: dict = field(default_factory=dict)
    learned_state: dict = field(default_factory=dict)
    reported_cycles: dict = field(default_factory=dict)
    wall_time_s: float = 0.0
    simulated_time_s: float = 0.0

    def reported_metrics(self) -> pd.DataFrame:
        """The rows the paper's comparison uses (reported == True)."""
        return self.metrics[self.metrics["reported"]].reset_index(drop=True)


def _load(written: dict, keep_dir: bool) -> RunResult:
    series = {(c, int(k)): pd.read_csv(p) for c, k, p in sorted(written["timeseries"])}
    learned = {c: Path(p).read_text() for c, p in written["learned_state_files"].items() if Path(p).exists()}
    return RunResult(case=written["case"], dir=Path(written["dir"]) if keep_dir else None,
                     metrics=pd.read_csv(written["metrics_file"]), timeseries=series, learned_state=learned,
                     reported_cycles=dict(written["reported_cycles"]), wall_time_s=written["wall_time_s"],
                     simulated_time_s=written["simulated_time_s"])


def override_texts(overrides) -> list[str]:
    """{"controllers.sofc.gamma": 0.5, "plant.friction": False} (or ["KEY=VALUE", ...]) as the
    "KEY=VALUE" texts of `armbench run --set`: the values in YAML (true/false, numbers that read back
    exactly, [a, b] lists, text as it is)."""
    if overrides is None:
        return []
    if isinstance(overrides, Mapping):
        return [f"{k}={_yaml_value(v)}" for k, v in overrides.items()]
    return [str(o) for o in overrides]


def _yaml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, (list, tuple)) or hasattr(v, "tolist"):
        items = v.tolist() if hasattr(v, "tolist") else v
        return "[" + ", ".join(_yaml_value(x) for x in items) + "]"
    return str(v)


def run(case_yaml: str | Path, out: str | Path | None = None, *, controllers: Sequence[str] | None = None,
        cycles: int | None = None, seed: int | None = None, initial_state: str | Path | None = None,
        actuators: str | Path | None = None, overrides: Mapping[str, object] | None = None,
        jobs: int = 2, force: bool = False, quiet: bool = True) -> RunResult:
    """Run a case file as `armbench run CASE --out OUT` and return its results as DataFrames.

    out            the results directory, written as the CLI writes it (the --out policy: a new path
                   or an empty directory; a previous run only with force=True; anything else raises
                   OutputRefused and nothing is written). None: a temporary directory, removed once
                   the results are loaded (RunResult.dir is then None).
    controllers    a subset of the case's controllers (--controllers), in the case's order by default
    cycles, seed, initial_state, actuators   as --cycles, --seed, --initial-state, --actuators
    overrides      {KEY: value} or ["KEY=VALUE", ...], as `--set KEY=VALUE`: any key of the case file
                   ("seed", "plant.friction", "parameters.sofc.gamma"), of one controller
                   ("controllers.sofc.gamma"), or of the actuator file ("plant.actuators.J3.motor.kt")
    jobs           controllers run in parallel (--jobs)
    Errors arrive as ConfigError, UsageError, OutputRefused or RuntimeError with the CLI's messages.
    The GIL is released while the case runs.
    """
    temp = None
    if out is None:
        temp = tempfile.mkdtemp(prefix="armbench_run_")
        out = Path(temp) / "run"
    try:
        written = _core.run_case(str(case_yaml), str(out), list(controllers) if controllers is not None else None,
                                 cycles, seed, None if initial_state is None else str(initial_state),
                                 None if actuators is None else str(actuators), override_texts(overrides), jobs,
                                 force, quiet)
        return _load(written, keep_dir=temp is None)
    finally:
        if temp is not None:
            shutil.rmtree(temp, ignore_errors=True)
