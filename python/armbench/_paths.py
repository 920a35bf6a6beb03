"""Where the committed model files (models/rvm1_slide.*) are for this installation of armbench.

The first directory that holds rvm1_slide.urdf, in this order: $ARMBENCH_MODELS_DIR; the prefix the
package is installed in (<prefix>/share/armbench/models beside <prefix>/lib/pythonX.Y/site-packages);
the install directory the C++ libraries were configured with; the source tree of a build tree.
"""
from __future__ import annotations

import os
from pathlib import Path

from . import _core

URDF_NAME = "rvm1_slide.urdf"
ACTUATORS_NAME = "rvm1_slide.actuators.yaml"


def _candidates() -> list[Path]:
    here = Path(__file__).resolve().parent
    found = []
    if os.environ.get("ARMBENCH_MODELS_DIR"):
        found.append(Path(os.environ["ARMBENCH_MODELS_DIR"]))
    if len(here.parents) >= 4:
        found.append(here.parents[3] / "share" / "armbench" / "models")
    found += [Path(_core._models_install_dir), Path(_core._models_source_dir)]
    return [p for p in found if str(p)]


def models_dir() -> Path:
    """The directory of the committed model files; FileNotFoundError naming every place looked at."""
    for d in _candidates():
        if (d / URDF_NAME).is_file():
            return d
    raise FileNotFoundError(
        "armbench: no " + URDF_NAME + " in any of: " + ", ".join(str(d) for d in _candidates())
        + " (set ARMBENCH_MODELS_DIR)")


def default_model_files() -> tuple[str, str]:
    """(urdf, actuators) of the committed RV-M1 model."""
    d = models_dir()
    return str(d / URDF_NAME), str(d / ACTUATORS_NAME)
